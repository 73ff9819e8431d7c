#include "device/run/run_failure.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace ballcloth::device {
namespace {

// Every code, with its numbers, its detail, a fit and a travel warning, comes back as it went.
TEST(RunFailure, GoesThroughJsonAndBack) {
  for (RunFailureCode code :
       {RunFailureCode::kNone, RunFailureCode::kAlreadyStarted, RunFailureCode::kInvalidParams,
        RunFailureCode::kBadDuration, RunFailureCode::kFitFailed, RunFailureCode::kNoPlan,
        RunFailureCode::kPositioningTimeout, RunFailureCode::kRecording, RunFailureCode::kTorqueOff,
        RunFailureCode::kStalled}) {
    RunFailure f(code, 2.5, -1.25, 3.0, "detail of " + std::to_string(static_cast<int>(code)));
    const auto back = runFailureFromJson(nlohmann::json::parse(toJson(f).dump()));
    ASSERT_TRUE(back) << toJson(f).dump();
    EXPECT_EQ(back->code, code);
    EXPECT_EQ(back->value, 2.5);
    EXPECT_EQ(back->x, -1.25);
    EXPECT_EQ(back->y, 3.0);
    EXPECT_EQ(back->detail, f.detail);
    EXPECT_FALSE(back->fit);
    EXPECT_FALSE(back->travel);
  }
  RunFailure fit(RunFailureCode::kFitFailed);
  model::LinearFit l;
  l.status = model::FitStatus::kTooFewSolved;
  l.error = "only 3 of 121";
  l.inputs = 121;
  l.solved = 3;
  fit.fit = l;
  const auto fitBack = runFailureFromJson(toJson(fit));
  ASSERT_TRUE(fitBack && fitBack->fit);
  EXPECT_EQ(fitBack->fit->status, model::FitStatus::kTooFewSolved);
  EXPECT_FALSE(fitBack->fit->ok);
  EXPECT_EQ(fitBack->fit->error, "only 3 of 121");
  EXPECT_EQ(fitBack->fit->solved, 3);
  EXPECT_EQ(fitBack->fit->inputs, 121);

  RunFailure plan(RunFailureCode::kNoPlan);
  model::SpinWarning w;
  w.code = model::SpinWarningCode::kExceedsTravel;
  w.PMm = 24.5;
  w.zLimitMm = 20.0;
  w.fHz = 0.5;
  w.omegaDegPerS = 15.0;
  w.fMinHz = 0.61;
  w.maxSpeedMmPerS = 40.0;
  plan.travel = w;
  const auto planBack = runFailureFromJson(toJson(plan));
  ASSERT_TRUE(planBack && planBack->travel);
  EXPECT_EQ(planBack->travel->code, model::SpinWarningCode::kExceedsTravel);
  EXPECT_EQ(planBack->travel->PMm, 24.5);
  EXPECT_EQ(planBack->travel->fMinHz, 0.61);
  EXPECT_EQ(planBack->travel->maxSpeedMmPerS, 40.0);
}

TEST(RunFailure, AnythingElseIsNotReadAsOne) {
  nlohmann::json j = toJson(RunFailure(RunFailureCode::kStalled, 2.0));
  EXPECT_TRUE(runFailureFromJson(j));
  j["code"] = "exploded";
  EXPECT_FALSE(runFailureFromJson(j));
  j = toJson(RunFailure(RunFailureCode::kStalled, 2.0));
  j.erase("value");
  EXPECT_FALSE(runFailureFromJson(j));
  EXPECT_FALSE(runFailureFromJson(nlohmann::json::array()));
  EXPECT_FALSE(runFailureFromJson("stalled"));
}

}  // namespace
}  // namespace ballcloth::device
