#include "model/exact_inverse.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ballcloth::model {
namespace {

class ExactInverseTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fit_ = fitLinearMap(params_);
    ASSERT_TRUE(fit_.ok) << fit_.error;
  }
  Params params_;
  EquilibriumSolver solver_{params_};
  LinearFit fit_;
};

// Round trip: the input found reproduces the target when solved again from cold.
TEST_F(ExactInverseTest, RoundTripsThroughTheForwardModel) {
  for (const Eigen::Vector2d& target :
       {Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 0), Eigen::Vector2d(-7, 8),
        Eigen::Vector2d(3, -14), Eigen::Vector2d(20, 5)}) {
    const ExactInverse inv = exactInverse(solver_, fit_.map, target);
    ASSERT_TRUE(inv.ok) << inv.error;
    EXPECT_LT((inv.XcAchieved - target).norm(), 1e-9);
    const Equilibrium again = solver_.solve(inv.u);
    ASSERT_TRUE(again.ok());
    EXPECT_LT((again.Xc - target).norm(), 1e-8) << target.transpose();
    EXPECT_LT((inv.equilibrium.u - inv.u).norm(), 1e-15);
    EXPECT_LE(inv.iterations, 8);
  }
}

// Inside |Xc| <= 10 mm the linear map is a good start (docs/model.md 4.1): the exact input differs
// from it by a small fraction of the travel, and the exact one is far closer to the target.
TEST_F(ExactInverseTest, ImprovesOnTheLinearInverse) {
  const Eigen::Vector2d target(6, 6);
  const Eigen::Vector2d uLinear = fit_.map.inverse(target);
  const double linearMiss = (solver_.solve(uLinear).Xc - target).norm();
  const ExactInverse inv = exactInverse(solver_, fit_.map, target);
  ASSERT_TRUE(inv.ok);
  EXPECT_LT((inv.u - uLinear).norm(), 4.0);
  EXPECT_GT(linearMiss, 1e-3);
  EXPECT_LT((inv.XcAchieved - target).norm(), 1e-6 * linearMiss);
}

TEST_F(ExactInverseTest, SaysWhenTheTargetIsOutOfReach) {
  const ExactInverse far = exactInverse(solver_, fit_.map, {200, 0});
  EXPECT_FALSE(far.ok);
  EXPECT_FALSE(far.error.empty());
  const ExactInverse nan = exactInverse(solver_, fit_.map, {std::nan(""), 0});
  EXPECT_FALSE(nan.ok);
  EXPECT_NE(nan.error.find("not finite"), std::string::npos);
  const ExactInverse degenerate = exactInverse(solver_, LinearMap{}, {1, 1});
  EXPECT_FALSE(degenerate.ok);
  EXPECT_NE(degenerate.error.find("degenerate"), std::string::npos);
  EXPECT_EQ(nan.status, ExactInverseStatus::kNotFinite);
  EXPECT_EQ(degenerate.status, ExactInverseStatus::kBadStart);
  EXPECT_NE(far.status, ExactInverseStatus::kOk);
  EXPECT_GT(far.missMm, 1.0);
}

// Started from a neighbour's equilibrium, Newton lands on the same input as from the linear start,
// and needs fewer iterations for a close target.
TEST_F(ExactInverseTest, WarmStartFromANeighbourAgreesAndIsCheaper) {
  const ExactInverse first = exactInverse(solver_, fit_.map, {11.9, 0});
  ASSERT_TRUE(first.ok) << first.error;
  const Eigen::Vector2d next(11.9 * std::cos(0.02), -11.9 * std::sin(0.02));
  const ExactInverse cold = exactInverse(solver_, fit_.map, next);
  const ExactInverse warm = exactInverseFrom(solver_, first.equilibrium, next);
  ASSERT_TRUE(cold.ok && warm.ok) << cold.error << warm.error;
  EXPECT_EQ(warm.status, ExactInverseStatus::kOk);
  EXPECT_LT((warm.u - cold.u).norm(), 1e-8);
  EXPECT_LT(warm.iterations, cold.iterations);
  EXPECT_LE(warm.iterations, 3);
  const ExactInverse unsolved = exactInverseFrom(solver_, Equilibrium{}, next);
  EXPECT_EQ(unsolved.status, ExactInverseStatus::kBadStart);
}

}  // namespace
}  // namespace ballcloth::model
