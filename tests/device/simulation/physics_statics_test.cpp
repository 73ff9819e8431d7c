#include "device/simulation/physics_statics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "model/equilibrium_solver.h"

namespace ballcloth::device {
namespace {

using Eigen::Vector2d;

double angleDeg(const Vector2d& a, const Vector2d& b) {
  return std::abs(std::remainder(std::atan2(a.y(), a.x()) - std::atan2(b.y(), b.x()),
                                 2.0 * std::numbers::pi)) *
         180.0 / std::numbers::pi;
}

// The physics is an independent plant, not the model: off centre it agrees with the model to the
// bounds docs/model.md states for the default settings (within 2.5 mm, within 10 degrees; the
// lattice lets the ball sink a little further than a continuous cloth would).
TEST(PhysicsStatics, OffCentreTheContactAgreesWithTheModel) {
  const model::Params p;
  const model::EquilibriumSolver solver(p);
  for (const Vector2d& z : {Vector2d(12.0, 0.0), Vector2d(-8.0, 16.0), Vector2d(4.0, -4.0)}) {
    const PhysicsStatics s = settlePhysics(p, {}, z);
    ASSERT_TRUE(s.ok) << s.failure->message;
    const model::Equilibrium eq = solver.solve(z);
    EXPECT_LE((s.Xc - eq.Xc).norm(), 2.5) << z.transpose() << ": " << s.Xc.transpose();
    EXPECT_LE(angleDeg(s.Xc, eq.Xc), 10.0) << z.transpose() << ": " << s.Xc.transpose();
    EXPECT_NEAR(s.xG.z(), eq.xG.z(), 2.0) << z.transpose();
    EXPECT_GT(s.settleS, 0.0);
    EXPECT_GT(s.cpuS, 0.0);
    EXPECT_LT(s.stretchPct, 2.0);
  }
}

TEST(PhysicsStatics, SwappingTheFingersMirrorsTheContact) {
  const model::Params p;
  const PhysicsStatics a = settlePhysics(p, {}, {12.0, 4.0});
  const PhysicsStatics b = settlePhysics(p, {}, {4.0, 12.0});
  ASSERT_TRUE(a.ok && b.ok);
  // The lattice is symmetric about the y axis; the mirror image of z1 <-> z2 is x -> -x.
  EXPECT_NEAR(a.Xc.x(), -b.Xc.x(), 0.05);
  EXPECT_NEAR(a.Xc.y(), b.Xc.y(), 0.05);
  EXPECT_NEAR(a.xG.z(), b.xG.z(), 0.05);
}

TEST(PhysicsStatics, ThePathToAnInputHardlyMatters) {
  const model::Params p;
  const Vector2d z(10.0, -6.0);
  PhysicsStaticsOptions fromLevel;
  fromLevel.path = SettlePath::kFromLevel;
  const PhysicsStatics a = settlePhysics(p, {}, z);
  const PhysicsStatics b = settlePhysics(p, {}, z, fromLevel);
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_LT((a.Xc - b.Xc).norm(), 0.2);
  EXPECT_LT(std::abs(a.xG.z() - b.xG.z()), 0.05);
}

TEST(PhysicsStatics, AFitOnACoarseGridReportsProgressAndFindsTheModelsB) {
  const model::Params p;
  PhysicsFitOptions options;
  options.grid = {8.0, 8.0};  // 3 x 3 inputs
  std::vector<model::FitProgress> calls;
  const PhysicsFit fit = fitPhysicsLinearMap(p, {}, options, [&](const model::FitProgress& f) {
    calls.push_back(f);
    return true;
  });
  ASSERT_TRUE(fit.fit.ok) << fit.fit.error;
  EXPECT_EQ(fit.fit.inputs, 9);
  EXPECT_EQ(fit.fit.solved, 9);
  ASSERT_EQ(fit.points.size(), 9u);
  // points[i * n + j] is at (v[i], v[j]).
  EXPECT_EQ(fit.points[1].u, Vector2d(-8.0, 0.0));
  EXPECT_EQ(fit.points[3].u, Vector2d(0.0, -8.0));
  int grid = 0;
  for (const auto& c : calls) grid += c.stage == model::FitStage::kSolvingGrid;
  EXPECT_EQ(grid, 9);
  EXPECT_EQ(calls.back().stage, model::FitStage::kFittingMap);
  // B's columns point where the model's do: raising z1 moves the ball towards (+0.87, +0.5).
  EXPECT_NEAR(fit.fit.map.B(0, 0), std::sqrt(3.0) / 2.0, 0.05);
  EXPECT_NEAR(fit.fit.map.B(1, 0), 0.5, 0.05);
  EXPECT_NEAR(fit.fit.map.B(0, 1), -std::sqrt(3.0) / 2.0, 0.05);
  EXPECT_NEAR(fit.fit.map.B(1, 1), 0.5, 0.05);
  EXPECT_GT(fit.fit.map.k, 0.5);
  EXPECT_LT(fit.fit.map.k, 1.1);
  EXPECT_GT(fit.cpuS, 0.0);
}

TEST(PhysicsStatics, AFitStopsWhenCancelled) {
  PhysicsFitOptions options;
  options.grid = {8.0, 8.0};
  int calls = 0;
  const PhysicsFit fit =
      fitPhysicsLinearMap(model::Params{}, {}, options, [&](const model::FitProgress& f) {
        ++calls;
        return f.solved < 2;
      });
  EXPECT_EQ(fit.fit.status, model::FitStatus::kCancelled);
  EXPECT_EQ(calls, 2) << "no input is settled after the callback says stop";
  EXPECT_EQ(fit.fit.error, "cancelled after 2 of 9 grid inputs");
}

TEST(PhysicsStatics, AFitRefusesBadSettingsAndGrids) {
  PhysicsSettings s;
  s.clothMassKg = -1.0;
  PhysicsFit fit = fitPhysicsLinearMap(model::Params{}, s);
  EXPECT_FALSE(fit.fit.ok);
  EXPECT_NE(fit.fit.error.find("cloth mass"), std::string::npos) << fit.fit.error;
  PhysicsFitOptions options;
  options.grid = {20.0, 3.0};
  fit = fitPhysicsLinearMap(model::Params{}, {}, options);
  EXPECT_EQ(fit.fit.status, model::FitStatus::kInvalidGrid);
}

}  // namespace
}  // namespace ballcloth::device
