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

// Inside |Xc| <= 10 mm the linear map is a good start (model.md section 4): the exact input differs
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
}

}  // namespace
}  // namespace ballcloth::model
