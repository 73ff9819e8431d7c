#include "device/run/feedback_loop.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "device/run/orbit_learning_loop.h"

namespace ballcloth::device {
namespace {

IdentifiedModel identified(double lagS) {
  IdentifiedModel id;
  id.map = {0.72, model::idealB()};
  id.kModel = 0.72;
  id.spinEfficiency = 0.8;
  id.lagS = lagS;
  return id;
}

RunPlan ellipse(double fHz) {
  RunPlan p;
  p.kind = PlanKind::kOrbit;
  p.fHz = fHz;
  p.orbit.type = model::OrbitType::kEllipse;
  p.orbit.param = 1.0;
  p.orbit.amplitudeMm = 8.0;
  p.orbit.fHz = fHz;
  return p;
}

FeedbackOptions learning() {
  FeedbackOptions o;
  o.learn = true;
  return o;
}

// With an identified model the plan's input leads the reference by the lag's phase at f; a loop
// that runs the input keeps that lead: before it has learned anything the hand gets what the
// open-loop plan gives, at every time of the cycle, and the loop's own input shifted by the lead.
TEST(FeedbackLoop, TheLoopsInputKeepsTheIdentifiedLagCompensation) {
  const model::Params params;
  const ResolvedPlan plan = resolvePlan(ellipse(0.5), identified(0.06), params, 20.0);
  ASSERT_TRUE(plan.ok) << plan.error;
  const double lead = lagAdvanceS(0.5, 0.06);
  ASSERT_GT(lead, 0.05);
  EXPECT_NEAR(plan.inputAdvanceS, lead, 1e-15);
  EXPECT_EQ(plan.lagS, 0.06);
  FeedbackLoopCreation loop = makeFeedbackLoop(learning(), plan, plan.map, params, 20.0);
  ASSERT_TRUE(loop.loop) << loop.error;
  const PlanInput run = runInput(loop.loop.get(), plan);
  const PlanInput own = loop.loop->input();
  for (int i = 0; i <= 40; ++i) {
    const double t = i * 0.05;
    EXPECT_LT((run(t) - plan.inputAt(t)).norm(), 1e-12) << t;
    EXPECT_LT((run(t) - own(t + lead)).norm(), 1e-12) << t;
    EXPECT_GT((run(t) - own(t)).norm(), 0.1) << t;  // the lead is not nothing
  }
  // Without an identified model there is no lead to keep.
  const ResolvedPlan plain = resolvePlan(ellipse(0.5), plan.map, params, 20.0);
  FeedbackLoopCreation plainLoop = makeFeedbackLoop(learning(), plain, plain.map, params, 20.0);
  ASSERT_TRUE(plainLoop.loop) << plainLoop.error;
  EXPECT_EQ(runInput(plainLoop.loop.get(), plain)(0.7), plainLoop.loop->input()(0.7));
  // And an open-loop run gets the plan's input, lead included.
  EXPECT_EQ(runInput(nullptr, plan)(0.7), plan.inputAt(0.7));
}

// The orbit learning is told the lag and the lead it runs on: its law leads the error by the lag
// the input's lead has not taken up, and a learning filter set far from the lag the planner
// believes is lowered to a gain that converges there, or refused with a message naming the option.
TEST(FeedbackLoop, TheOrbitLearningKnowsThePlantItLearnsOn) {
  const model::Params params;
  const ResolvedPlan plan = resolvePlan(ellipse(0.5), identified(0.06), params, 20.0);
  ASSERT_TRUE(plan.ok) << plan.error;
  FeedbackLoopCreation created = makeFeedbackLoop(learning(), plan, plan.map, params, 20.0);
  ASSERT_TRUE(created.loop) << created.error;
  const auto* loop = dynamic_cast<const OrbitLearningLoop*>(created.loop.get());
  ASSERT_NE(loop, nullptr);
  EXPECT_TRUE(loop->convergence().ok);
  EXPECT_EQ(loop->convergence().gain, kDefaultLearnGain);
  EXPECT_EQ(loop->learnsFrom(), ContactEstimate::kFused);

  FeedbackOptions far = learning();
  far.learnGain = 1.0;
  far.learnLagS = 0.35;  // the planner believes 0.06 s
  FeedbackLoopCreation lowered = makeFeedbackLoop(far, plan, plan.map, params, 20.0);
  ASSERT_TRUE(lowered.loop) << lowered.error;
  const SessionController status = lowered.loop->status();
  EXPECT_LT(status.gain, 1.0);
  EXPECT_NE(status.message.find("lowered"), std::string::npos) << status.message;

  far.learnLagS = 0.56;  // a quarter period ahead of what the planner believes
  FeedbackLoopCreation refused = makeFeedbackLoop(far, plan, plan.map, params, 20.0);
  EXPECT_FALSE(refused.loop);
  EXPECT_NE(refused.error.find("--learn-lag-s"), std::string::npos) << refused.error;
}

}  // namespace
}  // namespace ballcloth::device
