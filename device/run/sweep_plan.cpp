#include "device/run/sweep_plan.h"

#include <cmath>

#include "device/run/run_plan.h"
#include "model/number_text.h"
#include "model/spin_plan.h"

namespace ballcloth::device {
namespace {

constexpr double kMaxFHz = 10.0;  // validate(RunPlan)'s bound
// A raised f is rounded up to this step, so the CSV and the child's command line carry a short
// number that still fits the travel.
constexpr double kRaisedFStepHz = 1e-3;
// How far a run goes past its last whole cycle (sweep_plan.h).
constexpr double kTailCycles = 0.25;

model::SpinPlan spinAt(double targetDegPerS, double fHz, const model::LinearMap& map,
                       const model::Params& params, double zLimitMm) {
  RunPlan plan;
  plan.kind = PlanKind::kSpin;
  plan.spinDegPerS = targetDegPerS;
  plan.fHz = fHz;
  return model::planSpin(spinRequest(plan, map, params, zLimitMm));
}

}  // namespace

std::vector<double> paperSweepTargets() {
  constexpr int kTargets = 12;
  constexpr double kLo = 0.06;
  constexpr double kHi = 15.0;
  std::vector<double> targets;
  for (int i = 0; i < kTargets; ++i) {
    const double w = kLo * std::pow(kHi / kLo, i / double(kTargets - 1));
    // Two digits, divided by an exact power of ten so that each is the double its text reads as.
    const double scale = std::pow(10.0, 1.0 - std::floor(std::log10(w)));
    targets.push_back(std::round(w * scale) / scale);
  }
  return targets;
}

std::optional<std::string> validate(const SweepRequest& r) {
  using model::numberText;
  if (r.targetsDegPerS.empty()) return "--spin-deg-s: give at least one target rate";
  for (double w : r.targetsDegPerS) {
    if (!std::isfinite(w) || w <= 0.0) {
      return "--spin-deg-s: each target must be a finite rate > 0 deg/s, got " + numberText(w);
    }
  }
  if (r.repeats < 1) return "--repeats: must be at least 1, got " + std::to_string(r.repeats);
  if (!std::isfinite(r.fHz) || r.fHz <= 0.0 || r.fHz > kMaxFHz) {
    return "--f: must be in (0, 10] Hz, got " + numberText(r.fHz);
  }
  if (r.cycles < 1) return "--cycles: must be at least 1, got " + std::to_string(r.cycles);
  return std::nullopt;
}

SweepTargetPlan planSweepTarget(double targetDegPerS, double fHz, int cycles,
                                const model::LinearMap& map, const model::Params& params,
                                double zLimitMm) {
  using model::numberText;
  SweepTargetPlan t;
  t.targetDegPerS = targetDegPerS;
  model::SpinPlan spin = spinAt(targetDegPerS, fHz, map, params, zLimitMm);
  if (spin.ok && !spin.fits) {
    double raised = std::ceil(spin.fMinHz / kRaisedFStepHz) * kRaisedFStepHz;
    spin = spinAt(targetDegPerS, raised, map, params, zLimitMm);
    if (spin.ok && !spin.fits) {
      raised += kRaisedFStepHz;
      spin = spinAt(targetDegPerS, raised, map, params, zLimitMm);
    }
    if (raised > kMaxFHz) {
      t.error = "the target " + numberText(targetDegPerS) + " deg/s needs f >= " +
                numberText(raised) + " Hz to fit the travel of " + model::mmText(zLimitMm) +
                " mm, beyond the 10 Hz a run allows";
      return t;
    }
    t.fRaised = true;
  }
  if (!spin.ok || !spin.fits) {
    t.error = "the target " + numberText(targetDegPerS) + " deg/s: " +
              (spin.ok ? std::string("does not fit the travel") : spin.error);
    return t;
  }
  t.ok = true;
  t.fHz = spin.request.fHz;
  t.seconds = (cycles + kTailCycles) / t.fHz;
  t.radiusPlannedMm = spin.CMm;
  t.spinPlannedDegPerS = spin.dthetaRadPerCycle * t.fHz * 180.0 / M_PI;
  return t;
}

SweepSchedule scheduleSweep(const SweepRequest& r, const model::LinearMap& map,
                            const model::Params& params, double zLimitMm) {
  SweepSchedule s;
  if (auto e = validate(r)) {
    s.error = *e;
    return s;
  }
  std::vector<bool> loops;
  if (r.loops != SweepLoops::kClosed) loops.push_back(false);
  if (r.loops != SweepLoops::kOpen) loops.push_back(true);
  for (double w : r.targetsDegPerS) {
    const SweepTargetPlan target = planSweepTarget(w, r.fHz, r.cycles, map, params, zLimitMm);
    if (!target.ok) {
      s.error = target.error;
      return s;
    }
    for (bool closed : loops) {
      for (int k = 1; k <= r.repeats; ++k) s.jobs.push_back({target, k, closed});
    }
  }
  s.ok = true;
  return s;
}

std::vector<SweepTargetPlan> sweepModelCurve(double loDegPerS, double hiDegPerS, double fHz,
                                             const model::LinearMap& map,
                                             const model::Params& params, double zLimitMm,
                                             int points) {
  std::vector<SweepTargetPlan> curve;
  if (!(loDegPerS > 0.0) || !(hiDegPerS >= loDegPerS) || points < 2) return curve;
  const double step = std::log(hiDegPerS / loDegPerS) / (points - 1);
  for (int i = 0; i < points; ++i) {
    const double w = i + 1 == points ? hiDegPerS : loDegPerS * std::exp(step * i);
    SweepTargetPlan t = planSweepTarget(w, fHz, 1, map, params, zLimitMm);
    if (t.ok) curve.push_back(t);
  }
  return curve;
}

std::optional<SweepLoops> sweepLoopsFromString(const std::string& s) {
  if (s == "open") return SweepLoops::kOpen;
  if (s == "closed") return SweepLoops::kClosed;
  if (s == "both") return SweepLoops::kBoth;
  return std::nullopt;
}

}  // namespace ballcloth::device
