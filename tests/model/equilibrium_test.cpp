#include "model/equilibrium.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "model/equilibrium_solver.h"

namespace ballcloth::model {
namespace {

TEST(Anchors, FormTheTwoEquilateralTrianglesAroundTheOrigin) {
  const Params p;
  const Eigen::Vector2d u(3, -4);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    for (int j = i + 1; j < 3; ++j) {
      EXPECT_NEAR((anchorBase(p, i, {0, 0}) - anchorBase(p, j, {0, 0})).norm(), p.a, 1e-12);
      EXPECT_NEAR((anchorCloth(p, i) - anchorCloth(p, j)).norm(), p.A, 1e-12);
    }
    sum += anchorBase(p, i, {0, 0});
  }
  EXPECT_LT(sum.norm(), 1e-12);
  // docs/model.md section 1, written out.
  EXPECT_LT((anchorBase(p, 0, u) - Eigen::Vector3d(-37.5, -75 * std::sqrt(3.0) / 6, 3)).norm(),
            1e-12);
  EXPECT_LT((anchorBase(p, 1, u) - Eigen::Vector3d(37.5, -75 * std::sqrt(3.0) / 6, -4)).norm(),
            1e-12);
  EXPECT_LT((anchorBase(p, 2, u) - Eigen::Vector3d(0, 75 * std::sqrt(3.0) / 3, p.z3)).norm(),
            1e-12);
  EXPECT_LT((anchorCloth(p, 2) - Eigen::Vector2d(0, 150 * std::sqrt(3.0) / 3)).norm(), 1e-12);
  EXPECT_THROW(anchorBase(p, 3, u), std::out_of_range);
  EXPECT_THROW(anchorCloth(p, -1), std::out_of_range);
}

TEST(ConstraintResiduals, SeeEachEquationSeparately) {
  const Params p;
  const Equilibrium e = EquilibriumSolver(p).solve({4, 9});
  ASSERT_TRUE(e.ok());
  EXPECT_LT(constraintResiduals(p, e).lpNorm<Eigen::Infinity>(), 1e-9);
  Equilibrium longer = e;
  longer.l[1] += 1e-3;  // G_2 directly; G_5 and G_8 through the straight part
  const auto G = constraintResiduals(p, longer);
  EXPECT_NEAR(G[1], 1e-3, 1e-12);
  EXPECT_NEAR(G[4], 1e-3 * std::cos(e.gamma[1]), 1e-9);
  EXPECT_NEAR(G[7], 1e-3 * std::sin(e.gamma[1]), 1e-9);
  EXPECT_LT(std::abs(G[0]) + std::abs(G[2]), 1e-9);
  Equilibrium lower = e;
  lower.xG.z() -= 1e-3;  // only the vertical equations see a vertical shift
  const auto V = constraintResiduals(p, lower);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(V[i + 6], -1e-3, 1e-9);
    EXPECT_LT(std::abs(V[i + 3]), 1e-9);
  }
}

TEST(StrandCurve, HonoursTheRequestedArcResolution) {
  const Params p;
  const Equilibrium e = EquilibriumSolver(p).solve({0, 0});
  ASSERT_TRUE(e.ok());
  const auto c = strandCurve(p, e, 2, 5);
  ASSERT_EQ(c.size(), 6u);
  // Anchor 3 is on +y, so its strand climbs the ball's +y side.
  EXPECT_NEAR(c[4].y() - e.xG.y(), p.R * std::sin(e.gamma[2]), 1e-9);
  EXPECT_NEAR(c[4].x(), 0.0, 1e-9);
}

}  // namespace
}  // namespace ballcloth::model
