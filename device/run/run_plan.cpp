#include "device/run/run_plan.h"

#include <cmath>
#include <stdexcept>

#include "model/spin_plan.h"

namespace ballcloth::device {
namespace {

constexpr int kMinExactPoints = 8;
constexpr int kMaxExactPoints = 4096;

}  // namespace

std::string_view toString(InverseKind k) { return k == InverseKind::kExact ? "exact" : "linear"; }

std::optional<InverseKind> inverseKindFromString(std::string_view s) {
  if (s == "linear") return InverseKind::kLinear;
  if (s == "exact") return InverseKind::kExact;
  return std::nullopt;
}

std::optional<std::string> validate(const RunPlan& p) {
  if (!std::isfinite(p.fHz) || p.fHz <= 0.0 || p.fHz > 10.0) {
    return "plan: f must be in (0, 10] Hz, got " + std::to_string(p.fHz);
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
             std::to_string(p.spinDegPerS);
    }
    return std::nullopt;
  }
  model::Orbit o = p.orbit;
  o.fHz = p.fHz;
  return model::validate(o);
}

nlohmann::json toJson(const RunPlan& p) {
  nlohmann::json j;
  j["f_hz"] = p.fHz;
  if (p.kind == PlanKind::kSpin) {
    j["kind"] = "spin";
    j["spin_deg_s"] = p.spinDegPerS;
  } else {
    j["kind"] = "orbit";
    j["orbit"] = std::string(model::toString(p.orbit.type));
    j["param"] = p.orbit.param;
    j["amplitude_mm"] = p.orbit.amplitudeMm;
  }
  j["inverse"] = std::string(toString(p.inverse));
  if (p.inverse == InverseKind::kExact) j["exact_points"] = p.exactPoints;
  return j;
}

RunPlan runPlanFromJson(const nlohmann::json& j) {
  try {
    RunPlan p;
    p.fHz = j.at("f_hz").get<double>();
    const std::string kind = j.at("kind").get<std::string>();
    if (kind == "spin") {
      p.kind = PlanKind::kSpin;
      p.spinDegPerS = j.at("spin_deg_s").get<double>();
    } else if (kind == "orbit") {
      p.kind = PlanKind::kOrbit;
      const auto type = model::orbitTypeFromString(j.at("orbit").get<std::string>());
      if (!type) throw std::invalid_argument("unknown orbit type " + j.at("orbit").dump());
      p.orbit.type = *type;
      p.orbit.param = j.at("param").get<double>();
      p.orbit.amplitudeMm = j.at("amplitude_mm").get<double>();
      p.orbit.fHz = p.fHz;
    } else {
      throw std::invalid_argument("unknown plan kind \"" + kind + "\"");
    }
    if (j.contains("inverse")) {
      const std::string inverse = j.at("inverse").get<std::string>();
      const auto k = inverseKindFromString(inverse);
      if (!k) {
        throw std::invalid_argument("plan: unknown inverse \"" + inverse +
                                    "\" (linear or exact)");
      }
      p.inverse = *k;
    }
    if (j.contains("exact_points")) p.exactPoints = j.at("exact_points").get<int>();
    return p;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("plan: ") + e.what());
  }
}

ResolvedPlan resolvePlan(const RunPlan& plan, const model::LinearMap& map,
                         const model::Params& params, double zLimitMm) {
  ResolvedPlan r;
  r.plan = plan;
  if (auto e = validate(plan)) {
    r.error = *e;
    return r;
  }
  if (plan.kind == PlanKind::kSpin) {
    model::SpinRequest request;
    request.R = params.R;
    request.k = map.k;
    request.B = map.B;
    request.omegaDegPerS = plan.spinDegPerS;
    request.fHz = plan.fHz;
    request.zLimitMm = zLimitMm;
    const model::SpinPlan spin = model::planSpin(request);
    if (!spin.ok) {
      r.error = spin.error;
      return r;
    }
    // The exact inverse checks the travel on its own input below.
    if (!spin.fits && plan.inverse == InverseKind::kLinear) {
      r.error = "the spin of " + std::to_string(plan.spinDegPerS) +
                " deg/s at f = " + std::to_string(plan.fHz) + " Hz needs a finger amplitude of " +
                std::to_string(spin.PMm) + " mm, beyond the travel of " + std::to_string(zLimitMm) +
                " mm; f >= " + std::to_string(spin.fMinHz) + " Hz fits";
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

}  // namespace ballcloth::device
