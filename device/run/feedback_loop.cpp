#include "device/run/feedback_loop.h"

#include <cmath>
#include <stdexcept>

#include "device/run/orbit_learning_loop.h"
#include "device/run/spin_rate_loop.h"
#include "model/number_text.h"

namespace ballcloth::device {

namespace {

// A Lissajous orbit repeats after q cycles of f; learning over more than this many is refused.
constexpr double kMaxLearnedCyclesOfF = 16.0;

}  // namespace

PlanInput runInput(const FeedbackLoop* loop, const ResolvedPlan& plan) {
  if (!loop) return [plan](double tS) { return plan.inputAt(tS); };
  const PlanInput input = loop->input();
  const double advanceS = plan.inputAdvanceS;
  if (advanceS == 0.0) return input;
  return [input, advanceS](double tS) { return input(tS + advanceS); };
}

FeedbackLoopCreation makeFeedbackLoop(const FeedbackOptions& options, const ResolvedPlan& plan,
                                      const model::LinearMap& map, const model::Params& params,
                                      double zLimitMm) {
  FeedbackLoopCreation r;
  if (!options.any()) return r;
  if (auto e = validate(options, plan.plan)) {
    r.error = *e;
    return r;
  }
  try {
    if (options.closedLoop) {
      CircleLimits limits;
      limits.R = params.R;
      limits.k = map.k;
      limits.B = map.B;
      limits.zLimitMm = zLimitMm;
      limits.maxSpeedMmPerS = options.maxSpeedMmPerS;
      limits.f0Hz = plan.plan.fHz;
      limits.fMaxHz = options.fMaxHz;
      // With an identified model the plan's circle is made for the target over its spin
      // efficiency (run_plan.h): the loop starts from that efficiency, so it starts on that circle.
      if (plan.plannedSpinDegPerS > 0.0 && plan.plan.spinDegPerS > 0.0) {
        limits.initialEfficiency = plan.plan.spinDegPerS / plan.plannedSpinDegPerS;
      }
      r.loop = std::make_unique<SpinRateLoop>(plan.plan.spinDegPerS, limits, map);
    } else {
      const double cyclesOfF = plan.periodS * plan.reference.fHz;
      if (!std::isfinite(plan.periodS) || cyclesOfF > kMaxLearnedCyclesOfF + 1e-9) {
        r.error = "--learn needs an orbit that repeats within " +
                  model::numberText(kMaxLearnedCyclesOfF) + " cycles of f; this one repeats " +
                  (std::isfinite(plan.periodS) ? "after " + model::numberText(cyclesOfF)
                                               : std::string("never"));
        return r;
      }
      r.loop =
          std::make_unique<OrbitLearningLoop>(plan.reference, plan.periodS, map, options, zLimitMm,
                                              BelievedPlant{plan.lagS, plan.inputAdvanceS});
    }
  } catch (const std::invalid_argument& e) {
    r.error = e.what();
  }
  return r;
}

}  // namespace ballcloth::device
