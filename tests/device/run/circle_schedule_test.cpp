#include "device/run/circle_schedule.h"

#include <gtest/gtest.h>

#include "model/spin_plan.h"

namespace ballcloth::device {
namespace {

model::LinearMap idealMap() { return {1.0, model::idealB()}; }

TEST(CircleSchedule, MatchesTheSpinPlanBeforeAnyChange) {
  CircleSchedule s(idealMap(), 30.0, {10.0, 0.5});
  model::SpinRequest q;
  q.k = 1.0;
  q.omegaDegPerS = 360.0 * 0.5 * spinTurnsOfCircle(10.0, 30.0);
  q.fHz = 0.5;
  const model::SpinPlan plan = model::planSpin(q);
  ASSERT_TRUE(plan.ok);
  for (double t : {0.0, 0.3, 1.7, 5.1}) {
    EXPECT_LT((s.inputAt(t) - plan.inputAt(t)).norm(), 1e-9) << t;
    EXPECT_LT((s.referenceAt(t) - plan.contactAt(t)).norm(), 1e-9) << t;
  }
}

// A change lands at the first boundary after what the hand evaluated, ramps over that cycle and
// leaves the input continuous at both ends.
TEST(CircleSchedule, AChangeStartsAtTheNextBoundaryWithoutAStep) {
  CircleSchedule s(idealMap(), 30.0, {10.0, 0.5});
  s.inputAt(2.3);  // the hand is in cycle 1
  EXPECT_EQ(s.request({14.0, 0.8}), 2);
  EXPECT_EQ(s.positionAt(4.0).index, 2);
  EXPECT_NEAR(s.positionAt(4.0 + 1.0 / 0.8).startS, 4.0 + 1.0 / 0.8, 1e-12);
  for (double tb : {4.0, 4.0 + 1.0 / 0.8}) {
    EXPECT_LT((s.inputAt(tb - 1e-7) - s.inputAt(tb + 1e-7)).norm(), 1e-4) << tb;
  }
  EXPECT_NEAR(s.referenceAt(4.0 + 1.0 / 0.8).norm(), 14.0, 1e-9);
  EXPECT_NEAR(s.referenceAt(4.0).norm(), 10.0, 1e-9);
  // The ramp cycle's mean w lies between the two circles'.
  const double w = s.meanTurnsOfCycle(2);
  EXPECT_GT(w, spinTurnsOfCircle(10.0, 30.0));
  EXPECT_LT(w, spinTurnsOfCircle(14.0, 30.0));
  EXPECT_NEAR(s.meanTurnsOfCycle(5), spinTurnsOfCircle(14.0, 30.0), 1e-12);
}

// A change asked for before the last one started replaces it.
TEST(CircleSchedule, AChangeNotYetStartedIsReplaced) {
  CircleSchedule s(idealMap(), 30.0, {10.0, 0.5});
  s.inputAt(0.5);
  EXPECT_EQ(s.request({12.0, 0.5}), 1);
  EXPECT_EQ(s.request({13.0, 0.6}), 1);
  EXPECT_NEAR(s.latest().CMm, 13.0, 1e-12);
  EXPECT_NEAR(s.referenceAt(2.0 + 1.0 / 0.6).norm(), 13.0, 1e-9);
}

}  // namespace
}  // namespace ballcloth::device
