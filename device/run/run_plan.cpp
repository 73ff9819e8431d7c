#include "device/run/run_plan.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "device/hand/safety_limits.h"
#include "model/number_text.h"
#include "model/spin_plan.h"

namespace ballcloth::device {
namespace {

constexpr int kMinExactPoints = 8;
constexpr int kMaxExactPoints = 4096;

}  // namespace

std::optional<std::string> validate(const RunPlan& p) {
  if (p.kind == PlanKind::kExcite) return std::nullopt;  // its tones are fixed, f unused
  if (!std::isfinite(p.fHz) || p.fHz <= 0.0 || p.fHz > 10.0) {
    return "plan: f must be in (0, 10] Hz, got " + model::numberText(p.fHz);
  }
  if (p.inverse == InverseKind::kExact &&
      (p.exactPoints < kMinExactPoints || p.exactPoints > kMaxExactPoints)) {
    return "plan: the exact inverse needs " + std::to_string(kMinExactPoints) + " to " +
           std::to_string(kMaxExactPoints) + " points per period, got " +
           std::to_string(p.exactPoints);
  }
  if (p.kind == PlanKind::kSpin) {
    if (!std::isfinite(p.spinDegPerS) || p.spinDegPerS < 0.0) {
      return "plan: the spin rate must be finite and >= 0 deg/s, got " +
             model::numberText(p.spinDegPerS);
    }
    return std::nullopt;
  }
  model::Orbit o = p.orbit;
  o.fHz = p.fHz;
  return model::validate(o);
}

model::SpinRequest spinRequest(const RunPlan& plan, const model::LinearMap& map,
                               const model::Params& params, double zLimitMm) {
  model::SpinRequest request;
  request.R = params.R;
  request.k = map.k;
  request.B = map.B;
  request.omegaDegPerS = plan.spinDegPerS;
  request.fHz = plan.fHz;
  request.zLimitMm = zLimitMm;
  return request;
}

ResolvedPlan resolvePlan(const RunPlan& plan, const model::LinearMap& map,
                         const model::Params& params, double zLimitMm) {
  ResolvedPlan r;
  r.plan = plan;
  r.map = map;
  r.plannedSpinDegPerS = plan.spinDegPerS;
  if (auto e = validate(plan)) {
    r.error = *e;
    return r;
  }
  if (plan.kind == PlanKind::kExcite) {
    if (!(map.k > 0.0) || !(std::abs(map.B.determinant()) > 1e-9)) {
      r.error = "excitation: the map needs k > 0 and a regular B";
      return r;
    }
    model::Excitation e = model::defaultExcitation(zLimitMm, SafetyConfig{}.maxSpeedMmPerS);
    if (auto error = model::validate(e)) {
      r.error = *error;
      return r;
    }
    r.reference.amplitudeMm = 0.0;
    r.reference.fHz = 1.0 / e.periodS();
    r.periodS = e.periodS();
    r.excitation = std::move(e);
    r.ok = true;
    return r;
  }
  if (plan.kind == PlanKind::kSpin) {
    const model::SpinPlan spin = model::planSpin(spinRequest(plan, map, params, zLimitMm));
    if (!spin.ok) {
      r.error = spin.error;
      return r;
    }
    // The exact inverse checks the travel on its own input below.
    if (!spin.fits && plan.inverse == InverseKind::kLinear) {
      using model::mmText;
      using model::numberText;
      r.error = "the spin of " + numberText(plan.spinDegPerS) + " deg/s at f = " +
                numberText(plan.fHz) + " Hz needs a finger amplitude of " + mmText(spin.PMm) +
                " mm, beyond the travel of " + mmText(zLimitMm) + " mm; f >= " +
                numberText(spin.fMinHz) + " Hz fits";
      for (const model::SpinWarning& w : spin.warnings) {
        if (w.code == model::SpinWarningCode::kExceedsTravel) r.travel = w;
      }
      return r;
    }
    r.reference = spin.orbit();
  } else {
    r.reference = plan.orbit;
    r.reference.fHz = plan.fHz;
  }
  if (plan.inverse == InverseKind::kExact) {
    model::ExactPlanOptions options;
    options.points = plan.exactPoints;
    model::ExactPlan exact = model::planExactInput(r.reference, map, params, zLimitMm, options);
    if (!exact.ok) {
      r.error = "exact inverse: " + exact.error;
      return r;
    }
    r.exact = exact.report;
    r.input = std::move(exact.plan);
  } else {
    try {
      r.input.emplace(r.reference, map, zLimitMm);
    } catch (const std::invalid_argument& e) {
      r.error = e.what();
      return r;
    }
  }
  if (!r.input->fits()) {
    r.error = r.input->travelMessage();
    return r;
  }
  r.periodS = r.reference.periodS();
  r.ok = true;
  return r;
}

double lagAdvanceS(double fHz, double tauS) {
  if (!(fHz > 0.0) || !(tauS > 0.0)) return 0.0;
  const double w = 2.0 * std::numbers::pi * fHz;
  return std::atan(w * tauS) / w;
}

RunPlan compensatedPlan(const RunPlan& plan, const IdentifiedModel& identified) {
  RunPlan planned = plan;
  if (plan.kind == PlanKind::kSpin) {
    planned.spinDegPerS = plan.spinDegPerS / identified.spinEfficiency;
  }
  return planned;
}

ResolvedPlan resolvePlan(const RunPlan& plan, const IdentifiedModel& identified,
                         const model::Params& params, double zLimitMm) {
  if (plan.kind == PlanKind::kExcite) return resolvePlan(plan, identified.map, params, zLimitMm);
  if (auto e = validate(identified)) {
    ResolvedPlan r;
    r.plan = plan;
    r.error = "identified model: " + *e;
    return r;
  }
  const RunPlan planned = compensatedPlan(plan, identified);
  ResolvedPlan r = resolvePlan(planned, identified.map, params, zLimitMm);
  r.plan = plan;
  if (!r.ok && plan.kind == PlanKind::kSpin) {
    r.error = "with the identified spin efficiency " + model::numberText(identified.spinEfficiency) +
              ", " + r.error;
  }
  r.plannedSpinDegPerS = planned.spinDegPerS;
  r.lagS = identified.lagS;
  r.inputAdvanceS = lagAdvanceS(plan.fHz, identified.lagS);
  return r;
}

}  // namespace ballcloth::device
