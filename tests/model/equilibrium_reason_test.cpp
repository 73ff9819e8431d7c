#include "model/equilibrium_reason.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "model/equilibrium_solver.h"

namespace ballcloth::model {
namespace {

NoEquilibriumReason sample(NoEquilibriumCode code, NoEquilibriumContext context) {
  NoEquilibriumReason r;
  r.code = code;
  r.context = context;
  r.uMm = {1, 2};
  r.uFromMm = {0, 0};
  r.uEndMm = {12.5, -3};
  r.XcMm = {4, 5};
  r.geometry = ReducedFailure::kLengthsUnmet;
  r.anchor = 1;
  r.otherAnchor = 2;
  r.count = 60;
  r.value = -0.25;
  r.value2 = 0.5;
  r.valueMm = 301;
  r.limitMm = 300;
  r.paramsError = "R (ball radius) must be > 0 mm (got -3)";
  return r;
}

// Every code in every context has its own English text (kNone only says where it was).
TEST(EquilibriumReason, EveryCodeAndContextHasAnEnglishText) {
  std::set<std::string> texts;
  for (NoEquilibriumCode code : kAllNoEquilibriumCodes) {
    const std::string direct = describe(sample(code, NoEquilibriumContext::kDirect));
    EXPECT_EQ(direct.empty(), code == NoEquilibriumCode::kNone);
    if (code != NoEquilibriumCode::kNone) {
      EXPECT_TRUE(texts.insert(direct).second) << direct;
    }
    for (NoEquilibriumContext context : kAllNoEquilibriumContexts) {
      const std::string text = describe(sample(code, context));
      EXPECT_NE(text.find(direct), std::string::npos) << "the context wraps the cause: " << text;
    }
  }
  for (ReducedFailure f : kAllReducedFailures) EXPECT_FALSE(std::string(describe(f)).empty());
}

TEST(EquilibriumReason, EnglishTextsKeepTheirNumbers) {
  EXPECT_EQ(describe(sample(NoEquilibriumCode::kAnchorsOutOfReach, NoEquilibriumContext::kDirect)),
            "anchors 1 and 2 are 301 mm apart, more than the 2A = 300 mm of cloth between them: "
            "the cloth cannot reach");
  EXPECT_EQ(describe(sample(NoEquilibriumCode::kSlackStrand, NoEquilibriumContext::kContinuation)),
            "followed from u = (0, 0) mm, the equilibrium ends near u = (12.5, -3) mm: strand 1 "
            "would be slack (tension -0.25 N): no taut equilibrium");
  EXPECT_EQ(describe(sample(NoEquilibriumCode::kNoLowerPoint, NoEquilibriumContext::kLevelAnchors)),
            "no equilibrium even with level anchors: no lower feasible point near Xc = (4, 5) mm: "
            "the cloth lengths cannot be met: no ball position makes all three strands as long as "
            "the cloth from the contact point to its corners");
}

// The solver's data and its text agree, and the data says what the text says.
TEST(EquilibriumReason, TheSolverFillsTheCodeBehindEachReason) {
  const EquilibriumSolver solver(Params{});
  struct Case {
    Eigen::Vector2d u;
    NoEquilibriumCode code;
  };
  for (const Case& c : {Case{{1000, 0}, NoEquilibriumCode::kAnchorsOutOfReach},
                        Case{{60, 0}, NoEquilibriumCode::kSlackStrand},
                        Case{{std::nan(""), 0}, NoEquilibriumCode::kInputNotFinite}}) {
    const Equilibrium e = solver.solve(c.u);
    ASSERT_FALSE(e.ok());
    EXPECT_EQ(e.why.code, c.code) << e.reason;
    EXPECT_EQ(e.reason, describe(e.why));
  }
  const Equilibrium slack = solver.solve({60, 0});
  EXPECT_EQ(slack.why.anchor, 1);
  EXPECT_LE(slack.why.value, 0.0) << "the tension of a slack strand";

  const Equilibrium unreachable = solver.solve({200, 0});
  ASSERT_FALSE(unreachable.ok());
  EXPECT_EQ(unreachable.why.context, NoEquilibriumContext::kContinuation);
  EXPECT_EQ(unreachable.why.geometry, ReducedFailure::kLengthsUnmet);
  EXPECT_EQ(unreachable.reason, describe(unreachable.why));

  Params bad;
  bad.R = -3;
  const Equilibrium invalid = EquilibriumSolver(bad).solve({0, 0});
  EXPECT_EQ(invalid.why.code, NoEquilibriumCode::kInvalidParams);
  EXPECT_EQ(invalid.reason, invalid.why.paramsError);

  const Equilibrium good = solver.solve({0, 0});
  ASSERT_TRUE(good.ok());
  EXPECT_EQ(good.why.code, NoEquilibriumCode::kNone);
  EXPECT_TRUE(good.reason.empty());
}

}  // namespace
}  // namespace ballcloth::model
