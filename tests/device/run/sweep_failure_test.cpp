#include "device/run/sweep_failure.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace ballcloth::device {
namespace {

TEST(SweepFailure, GoesThroughJsonAndBack) {
  SweepFailure f;
  f.code = SweepFailureCode::kRunFailed;
  f.targetDegPerS = 0.06;
  f.repeat = 4;
  f.closedLoop = true;
  f.exitStatus = 1;
  f.run = RunFailure(RunFailureCode::kPositioningTimeout, 5.0, 1.5, -2.0);
  f.detail = "ballcloth-cli run: the run failed: ...";
  f.message = "target 0.06 deg/s, repeat 4 (closed loop): the run exited with status 1: ...";
  const auto back = sweepFailureFromJson(nlohmann::json::parse(toJson(f).dump()));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->code, SweepFailureCode::kRunFailed);
  EXPECT_EQ(back->targetDegPerS, 0.06);
  EXPECT_EQ(back->repeat, 4);
  EXPECT_TRUE(back->closedLoop);
  EXPECT_EQ(back->exitStatus, 1);
  ASSERT_TRUE(back->run);
  EXPECT_EQ(back->run->code, RunFailureCode::kPositioningTimeout);
  EXPECT_EQ(back->run->x, 1.5);
  EXPECT_EQ(back->detail, f.detail);
  EXPECT_EQ(back->message, f.message);

  for (SweepFailureCode code : {SweepFailureCode::kRunExited, SweepFailureCode::kNotStarted,
                                SweepFailureCode::kBadSummary, SweepFailureCode::kUnscored}) {
    SweepFailure other;
    other.code = code;
    other.session = "/s";
    const auto again = sweepFailureFromJson(toJson(other));
    ASSERT_TRUE(again) << toJson(other).dump();
    EXPECT_EQ(again->code, code);
    EXPECT_EQ(again->session, "/s");
    EXPECT_FALSE(again->run);
  }
}

// A run that failed must carry its failure; an unknown code or a damaged run is not a failure.
TEST(SweepFailure, AnythingElseIsNotReadAsOne) {
  SweepFailure f;
  f.code = SweepFailureCode::kRunFailed;
  EXPECT_FALSE(sweepFailureFromJson(toJson(f)));
  f.run = RunFailure(RunFailureCode::kStalled, 2.0);
  nlohmann::json j = toJson(f);
  EXPECT_TRUE(sweepFailureFromJson(j));
  j["run"]["code"] = "exploded";
  EXPECT_FALSE(sweepFailureFromJson(j));
  j = toJson(f);
  j["code"] = "exploded";
  EXPECT_FALSE(sweepFailureFromJson(j));
  j = toJson(f);
  j.erase("repeat");
  EXPECT_FALSE(sweepFailureFromJson(j));
}

}  // namespace
}  // namespace ballcloth::device
