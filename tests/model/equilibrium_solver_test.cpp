#include "model/equilibrium_solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "reference_equilibrium_support.h"

namespace ballcloth::model {
namespace {

using testing::referenceMinimum;
using testing::referenceShape;

constexpr double kResidualLimitMm = 1e-9;

Params bench() { return Params{}; }

Params with(double a, double R) {
  Params p;
  p.a = a;
  p.R = R;
  return p;
}

TEST(EquilibriumSolver, LevelAnchorsCentreTheContactPoint) {
  for (const Params& p : {bench(), with(35, 10), with(105, 30)}) {
    const Equilibrium e = EquilibriumSolver(p).solve({0, 0});
    ASSERT_TRUE(e.ok()) << e.reason;
    EXPECT_LT(e.Xc.norm(), 1e-9);
    EXPECT_LT(e.xG.head<2>().norm(), 1e-9);
    EXPECT_NEAR(e.l[0], p.A / std::sqrt(3.0), 1e-9);
    EXPECT_NEAR(e.gamma[0], e.gamma[1], 1e-12);
    EXPECT_NEAR(e.gamma[0], e.gamma[2], 1e-12);
    EXPECT_LT(e.xG.z(), 0.0);  // the ball hangs below the anchors
  }
}

TEST(EquilibriumSolver, SymmetricInputIsRelativeToTheFixedAnchor) {
  Params p = bench();
  p.z3 = 7.0;
  const Equilibrium e = EquilibriumSolver(p).solve({7, 7});
  ASSERT_TRUE(e.ok()) << e.reason;
  EXPECT_LT(e.Xc.norm(), 1e-9);
  const Equilibrium level = EquilibriumSolver(bench()).solve({0, 0});
  EXPECT_NEAR(e.xG.z(), level.xG.z() + 7.0, 1e-9);
}

// docs/model.md section 3.7: raising z1 pushes the ball towards (+0.87, +0.50), raising z2 towards
// (-0.87, +0.50). Lowering reverses the direction.
TEST(EquilibriumSolver, EachInputPushesTheBallItsWay) {
  const EquilibriumSolver solver(bench());
  const Eigen::Vector2d away1(std::sqrt(3.0) / 2, 0.5);
  const Eigen::Vector2d away2(-std::sqrt(3.0) / 2, 0.5);
  for (double dz : {0.5, 5.0, 20.0}) {
    const Equilibrium e1 = solver.solve({dz, 0});
    const Equilibrium e2 = solver.solve({0, dz});
    const Equilibrium e1Down = solver.solve({-dz, 0});
    ASSERT_TRUE(e1.ok() && e2.ok() && e1Down.ok());
    EXPECT_GT(e1.Xc.normalized().dot(away1), std::cos(5.0 * std::numbers::pi / 180)) << dz;
    EXPECT_GT(e2.Xc.normalized().dot(away2), std::cos(5.0 * std::numbers::pi / 180)) << dz;
    EXPECT_LT(e1Down.Xc.normalized().dot(away1), -std::cos(5.0 * std::numbers::pi / 180)) << dz;
    // Raising a front anchor lifts the ball, too.
    EXPECT_GT(e1.xG.z(), solver.solve({0, 0}).xG.z());
  }
}

// Swapping z1 and z2 mirrors the set-up in the plane x = 0.
TEST(EquilibriumSolver, SwappingTheInputsMirrorsTheSolution) {
  const EquilibriumSolver solver(bench());
  for (const Eigen::Vector2d& u : {Eigen::Vector2d(3, -11), Eigen::Vector2d(20, 4)}) {
    const Equilibrium e = solver.solve(u);
    const Equilibrium m = solver.solve({u[1], u[0]});
    ASSERT_TRUE(e.ok() && m.ok());
    EXPECT_NEAR(e.Xc.x(), -m.Xc.x(), 1e-9);
    EXPECT_NEAR(e.Xc.y(), m.Xc.y(), 1e-9);
    EXPECT_NEAR(e.xG.z(), m.xG.z(), 1e-9);
    EXPECT_NEAR(e.gamma[0], m.gamma[1], 1e-9);
  }
}

TEST(EquilibriumSolver, AllNineConstraintsHoldOverTheBenchGrid) {
  const EquilibriumSolver solver(bench());
  for (double z1 = -20; z1 <= 20; z1 += 8) {
    for (double z2 = -20; z2 <= 20; z2 += 8) {
      const Equilibrium e = solver.solve({z1, z2});
      ASSERT_TRUE(e.ok()) << z1 << ", " << z2 << ": " << e.reason;
      const double worst = constraintResiduals(bench(), e).lpNorm<Eigen::Infinity>();
      EXPECT_LT(worst, kResidualLimitMm);
      EXPECT_DOUBLE_EQ(e.maxResidualMm, worst);
      EXPECT_GT(e.iterations, 0);
      EXPECT_TRUE(e.reason.empty());
    }
  }
}

// A second method (Ceres on the printed constraints plus Nelder-Mead on zG) finds the same minimum.
// Nelder-Mead locates a quadratic minimum to ~sqrt(rounding / curvature), so 1e-3 mm on Xc and
// 1e-8 mm on zG.
TEST(EquilibriumSolver, AgreesWithAnIndependentMinimisation) {
  struct Case {
    Params p;
    Eigen::Vector2d u;
  };
  const Case cases[] = {{bench(), {0, 0}},       {bench(), {12, -5}},    {bench(), {-20, -20}},
                        {bench(), {20, -20}},    {with(35, 10), {8, 3}}, {with(105, 30), {-15, 10}},
                        {with(55, 30), {-7, 13}}};
  for (const Case& c : cases) {
    const Equilibrium e = EquilibriumSolver(c.p).solve(c.u);
    ASSERT_TRUE(e.ok()) << e.reason;
    const auto ref = referenceMinimum(c.p, c.u, Eigen::Vector2d(1.0, -1.0), 4.0);
    ASSERT_TRUE(ref.ok) << "a=" << c.p.a << " R=" << c.p.R << " u=" << c.u.transpose();
    EXPECT_LT((ref.Xc - e.Xc).norm(), 1e-3)
        << "a=" << c.p.a << " R=" << c.p.R << " u=" << c.u.transpose();
    EXPECT_NEAR(ref.shape.xG.z(), e.xG.z(), 1e-8);
    EXPECT_LT((ref.shape.xG - e.xG).norm(), 1e-3);
    EXPECT_LT((ref.shape.gamma - e.gamma).norm(), 1e-4);
  }
}

// With the anchors inside the ball's silhouette (a/sqrt(3) = 26 mm < R = 30 mm) the strands wrap
// past the equator and, for one Xc, the strand lengths admit more than one ball position. Started
// on the solver's branch the independent method finds the same minimum; started on its own, it
// settles on a branch whose minimum is higher.
TEST(EquilibriumSolver, FindsTheLowerBranchWhenTheAnchorsStandOverTheBall) {
  const Params p = with(45, 30);
  const Eigen::Vector2d u(16, 0);
  const Equilibrium e = EquilibriumSolver(p).solve(u);
  ASSERT_TRUE(e.ok()) << e.reason;
  EXPECT_GT(e.gamma.minCoeff(), std::numbers::pi / 2);
  const auto same = referenceMinimum(p, u, e.Xc + Eigen::Vector2d(1, -1), 2.0, e.xG);
  ASSERT_TRUE(same.ok);
  EXPECT_LT((same.Xc - e.Xc).norm(), 1e-3);
  EXPECT_NEAR(same.shape.xG.z(), e.xG.z(), 1e-8);
  const auto own = referenceMinimum(p, u, Eigen::Vector2d(1, -1), 4.0);
  ASSERT_TRUE(own.ok);
  EXPECT_GT(own.shape.xG.z(), e.xG.z() - 1e-8);
}

// Second-order check: along the constraint manifold (xG re-solved by the independent method for
// each displaced contact point) zG rises in every direction away from the solution.
TEST(EquilibriumSolver, ZGRisesInEveryDirectionAwayFromTheSolution) {
  for (const Params& p : {bench(), with(105, 10)}) {
    for (const Eigen::Vector2d& u : {Eigen::Vector2d(0, 0), Eigen::Vector2d(-9, 17)}) {
      const Equilibrium e = EquilibriumSolver(p).solve(u);
      ASSERT_TRUE(e.ok()) << e.reason;
      for (int k = 0; k < 16; ++k) {
        const double angle = 2 * std::numbers::pi * k / 16;
        const Eigen::Vector2d dir(std::cos(angle), std::sin(angle));
        for (double step : {0.01, 0.1, 1.0}) {
          const auto s = referenceShape(p, u, e.Xc + step * dir, e.xG, e.gamma);
          ASSERT_TRUE(s.ok);
          // A quadratic rise of at least ~1e-4 of step^2 (the curvature is ~5e-3 / mm); 1e-12 mm
          // is far below that and far above rounding.
          EXPECT_GT(s.xG.z() - e.xG.z(), 1e-12) << "direction " << k << " step " << step;
        }
      }
    }
  }
}

TEST(EquilibriumSolver, TensionsCarryTheBallsWeight) {
  const Params p = bench();
  const Equilibrium e = EquilibriumSolver(p).solve({6, -13});
  ASSERT_TRUE(e.ok());
  // Tangent of each strand taken from the drawn curve: from the tangent point to the anchor.
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    const auto& curve = e.curves[i];
    const Eigen::Vector3d t = (curve.back() - curve[curve.size() - 2]).normalized();
    EXPECT_GT(e.tensionN[i], 0.0);
    force += e.tensionN[i] * t;
  }
  EXPECT_LT((force - Eigen::Vector3d(0, 0, p.massKg * p.gMPerS2)).norm(), 1e-9);
}

TEST(EquilibriumSolver, CurvesRunFromTheLowestPointOverTheBallToTheAnchors) {
  const Params p = bench();
  const Equilibrium e = EquilibriumSolver(p).solve({-4, 15});
  ASSERT_TRUE(e.ok());
  for (int i = 0; i < 3; ++i) {
    const auto& c = e.curves[i];
    ASSERT_EQ(c.size(), 17u);
    EXPECT_LT((c.front() - (e.xG - Eigen::Vector3d(0, 0, p.R))).norm(), 1e-12);
    EXPECT_LT((c.back() - anchorBase(p, i, e.u)).norm(), 1e-12);
    for (std::size_t j = 0; j + 1 < c.size(); ++j) EXPECT_NEAR((c[j] - e.xG).norm(), p.R, 1e-9);
    // The straight part leaves the ball tangentially and has the rest of the cloth's length.
    const Eigen::Vector3d tangentPoint = c[c.size() - 2];
    const Eigen::Vector3d segment = c.back() - tangentPoint;
    EXPECT_NEAR(segment.dot(tangentPoint - e.xG), 0.0, 1e-8);
    EXPECT_NEAR(segment.norm(), e.l[i] - p.R * e.gamma[i], 1e-9);
  }
}

TEST(EquilibriumSolver, WarmStartGivesTheColdAnswerInFewerIterations) {
  const EquilibriumSolver solver(bench());
  const Equilibrium from = solver.solve({5, 5});
  for (const Eigen::Vector2d& u : {Eigen::Vector2d(5.2, 4.9), Eigen::Vector2d(9, 1)}) {
    const Equilibrium cold = solver.solve(u);
    const Equilibrium warm = solver.solve(u, from);
    ASSERT_TRUE(cold.ok() && warm.ok());
    EXPECT_LT((cold.Xc - warm.Xc).norm(), 1e-9);
    EXPECT_LT((cold.xG - warm.xG).norm(), 1e-9);
    EXPECT_LE(warm.iterations, cold.iterations);
  }
}

TEST(EquilibriumSolver, AHopelessWarmStartFallsBackToCold) {
  const EquilibriumSolver solver(bench());
  Equilibrium bogus = solver.solve({0, 0});
  bogus.Xc = {70, -60};  // off the cloth
  bogus.xG = {500, 0, 300};
  const Equilibrium e = solver.solve({10, -3}, bogus);
  ASSERT_TRUE(e.ok()) << e.reason;
  EXPECT_LT((e.Xc - solver.solve({10, -3}).Xc).norm(), 1e-9);
  // A failed warm start is no start at all.
  const Equilibrium failed = solver.solve({1000, 0});
  EXPECT_TRUE(solver.solve({2, 2}, failed).ok());
}

TEST(EquilibriumSolver, InputJacobianMatchesFiniteDifferences) {
  const EquilibriumSolver solver(bench());
  for (const Eigen::Vector2d& u : {Eigen::Vector2d(0, 0), Eigen::Vector2d(-12, 18)}) {
    const Equilibrium e = solver.solve(u);
    const auto J = solver.inputJacobian(e);
    ASSERT_TRUE(J.has_value());
    const double h = 1e-3;
    for (int j = 0; j < 2; ++j) {
      const Eigen::Vector2d du = h * Eigen::Vector2d::Unit(j);
      const Eigen::Vector2d fd =
          (solver.solve(u + du, e).Xc - solver.solve(u - du, e).Xc) / (2 * h);
      // Central differences: O(h^2) truncation ~1e-7 plus 1e-12 / h rounding.
      EXPECT_LT((J->col(j) - fd).norm(), 1e-6);
    }
  }
  EXPECT_FALSE(solver.inputJacobian(solver.solve({1000, 0})).has_value());
}

TEST(EquilibriumSolver, ReportsWhyThereIsNoEquilibrium) {
  const EquilibriumSolver solver(bench());
  const Equilibrium farApart = solver.solve({1000, 0});
  EXPECT_EQ(farApart.status, EquilibriumStatus::kNoEquilibrium);
  EXPECT_NE(farApart.reason.find("2A = 300 mm"), std::string::npos) << farApart.reason;

  const Equilibrium unreachable = solver.solve({200, 0});
  EXPECT_EQ(unreachable.status, EquilibriumStatus::kNoEquilibrium);
  EXPECT_NE(unreachable.reason.find("cloth lengths cannot be met"), std::string::npos)
      << unreachable.reason;

  const Equilibrium slack = solver.solve({60, 0});
  EXPECT_EQ(slack.status, EquilibriumStatus::kNoEquilibrium);
  EXPECT_NE(slack.reason.find("strand 1 would be slack"), std::string::npos) << slack.reason;

  const Equilibrium intoBall = solver.solve({-80, 0});
  EXPECT_EQ(intoBall.status, EquilibriumStatus::kNoEquilibrium);
  EXPECT_NE(intoBall.reason.find("inside the ball"), std::string::npos) << intoBall.reason;
  EXPECT_FALSE(intoBall.ok());
  EXPECT_TRUE(intoBall.curves[0].empty());
}

TEST(EquilibriumSolver, RefusesBadParamsAndInputs) {
  Params p = bench();
  p.R = -3;
  const Equilibrium badParams = EquilibriumSolver(p).solve({0, 0});
  EXPECT_EQ(badParams.status, EquilibriumStatus::kInvalidParams);
  EXPECT_NE(badParams.reason.find("R (ball radius) must be > 0 mm (got -3)"), std::string::npos);

  const Equilibrium nan = EquilibriumSolver(bench()).solve({std::nan(""), 0});
  EXPECT_EQ(nan.status, EquilibriumStatus::kInvalidInput);
  EXPECT_NE(nan.reason.find("not finite"), std::string::npos);
  const Equilibrium inf =
      EquilibriumSolver(bench()).solve({0, INFINITY}, EquilibriumSolver(bench()).solve({0, 0}));
  EXPECT_EQ(inf.status, EquilibriumStatus::kInvalidInput);
}

}  // namespace
}  // namespace ballcloth::model
