#include "device/run/sweep_plan.h"

#include <gtest/gtest.h>

#include "model/linear_map.h"
#include "model/spin_plan.h"

namespace ballcloth::device {
namespace {

constexpr double kZLimitMm = 20.0;

model::LinearMap fittedMap(const model::Params& p) {
  const model::LinearFit fit = model::fitLinearMap(p);
  EXPECT_TRUE(fit.ok) << fit.error;
  return fit.map;
}

model::SpinPlan spinAt(double w, double fHz, const model::LinearMap& map, const model::Params& p) {
  model::SpinRequest r;
  r.R = p.R;
  r.k = map.k;
  r.B = map.B;
  r.omegaDegPerS = w;
  r.fHz = fHz;
  r.zLimitMm = kZLimitMm;
  return model::planSpin(r);
}

TEST(SweepPlan, ATargetThatFitsKeepsTheGivenFAndThePlannersCircle) {
  const model::Params p;
  const model::LinearMap map = fittedMap(p);
  const SweepTargetPlan t = planSweepTarget(5.0, 0.5, 4, map, p, kZLimitMm);
  ASSERT_TRUE(t.ok) << t.error;
  EXPECT_FALSE(t.fRaised);
  EXPECT_DOUBLE_EQ(t.fHz, 0.5);
  EXPECT_DOUBLE_EQ(t.seconds, 8.5);  // 4 cycles and a quarter at 0.5 Hz
  EXPECT_DOUBLE_EQ(t.radiusPlannedMm, spinAt(5.0, 0.5, map, p).CMm);
  // dtheta_r f = omega when the plan fits (docs/model.md section 6).
  EXPECT_NEAR(t.spinPlannedDegPerS, 5.0, 1e-9);
}

// The f rule: a target beyond the travel at the given f runs at the lowest f that fits, rounded up
// to 1 mHz; 1 mHz less does not fit.
TEST(SweepPlan, ATargetBeyondTheTravelRunsAtTheLowestFThatFits) {
  const model::Params p;
  const model::LinearMap map = fittedMap(p);
  const double w = 40.0;
  ASSERT_FALSE(spinAt(w, 0.5, map, p).fits);
  const SweepTargetPlan t = planSweepTarget(w, 0.5, 3, map, p, kZLimitMm);
  ASSERT_TRUE(t.ok) << t.error;
  EXPECT_TRUE(t.fRaised);
  EXPECT_GT(t.fHz, 0.5);
  EXPECT_TRUE(spinAt(w, t.fHz, map, p).fits);
  EXPECT_FALSE(spinAt(w, t.fHz - 1e-3, map, p).fits);
  EXPECT_GE(t.fHz, spinAt(w, 0.5, map, p).fMinHz);
  EXPECT_DOUBLE_EQ(t.seconds, 3.25 / t.fHz);
  EXPECT_NEAR(t.spinPlannedDegPerS, w, 1e-9);
}

TEST(SweepPlan, ATargetNoFUpTo10HzFitsIsRefusedWithItsRate) {
  const model::Params p;
  const model::LinearMap map = fittedMap(p);
  const SweepTargetPlan t = planSweepTarget(5000.0, 0.5, 4, map, p, kZLimitMm);
  EXPECT_FALSE(t.ok);
  EXPECT_NE(t.error.find("5000 deg/s"), std::string::npos) << t.error;
  EXPECT_NE(t.error.find("10 Hz"), std::string::npos) << t.error;
}

TEST(SweepPlan, ValidateNamesTheOption) {
  SweepRequest r;
  r.targetsDegPerS = {1.0};
  EXPECT_FALSE(validate(r));
  const auto refused = [](SweepRequest bad, const std::string& option) {
    const auto e = validate(bad);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->rfind(option, 0), 0U) << *e;
  };
  SweepRequest none = r;
  none.targetsDegPerS.clear();
  refused(none, "--spin-deg-s");
  SweepRequest zero = r;
  zero.targetsDegPerS = {1.0, 0.0};
  refused(zero, "--spin-deg-s");
  SweepRequest repeats = r;
  repeats.repeats = 0;
  refused(repeats, "--repeats");
  SweepRequest f = r;
  f.fHz = 11.0;
  refused(f, "--f");
  SweepRequest cycles = r;
  cycles.cycles = 0;
  refused(cycles, "--cycles");
}

TEST(SweepPlan, TheScheduleRunsEveryTargetLoopAndRepeat) {
  const model::Params p;
  const model::LinearMap map = fittedMap(p);
  SweepRequest r;
  r.targetsDegPerS = {1.0, 5.0};
  r.repeats = 3;
  r.loops = SweepLoops::kBoth;
  const SweepSchedule s = scheduleSweep(r, map, p, kZLimitMm);
  ASSERT_TRUE(s.ok) << s.error;
  ASSERT_EQ(s.jobs.size(), 12U);
  EXPECT_DOUBLE_EQ(s.jobs[0].target.targetDegPerS, 1.0);
  EXPECT_FALSE(s.jobs[0].closedLoop);
  EXPECT_EQ(s.jobs[2].repeat, 3);
  EXPECT_TRUE(s.jobs[3].closedLoop);
  EXPECT_DOUBLE_EQ(s.jobs[11].target.targetDegPerS, 5.0);
  EXPECT_TRUE(s.jobs[11].closedLoop);
}

TEST(SweepPlan, TheModelCurveSpansTheTargetsOnALogScale) {
  const model::Params p;
  const model::LinearMap map = fittedMap(p);
  const auto curve = sweepModelCurve(0.06, 15.0, 0.5, map, p, kZLimitMm, 20);
  ASSERT_EQ(curve.size(), 20U);
  EXPECT_DOUBLE_EQ(curve.front().targetDegPerS, 0.06);
  EXPECT_DOUBLE_EQ(curve.back().targetDegPerS, 15.0);
  EXPECT_NEAR(curve[1].targetDegPerS / curve[0].targetDegPerS,
              curve[19].targetDegPerS / curve[18].targetDegPerS, 1e-9);
  for (std::size_t i = 1; i < curve.size(); ++i) {
    EXPECT_GT(curve[i].radiusPlannedMm, curve[i - 1].radiusPlannedMm);  // C grows with omega
  }
}

TEST(SweepPlan, ThePapersTargetsAreTwelveRatesFromPointZeroSixToFifteen) {
  const std::vector<double> expected = {0.06, 0.099, 0.16, 0.27, 0.45, 0.74,
                                        1.2,  2.0,   3.3,  5.5,  9.1,  15.0};
  const std::vector<double> targets = paperSweepTargets();
  ASSERT_EQ(targets.size(), expected.size());
  for (std::size_t i = 0; i < targets.size(); ++i) EXPECT_NEAR(targets[i], expected[i], 1e-12) << i;
  SweepRequest r;
  r.targetsDegPerS = targets;
  EXPECT_FALSE(validate(r).has_value());
}

}  // namespace
}  // namespace ballcloth::device
