#include "device/simulation/physics_ball.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "model/equilibrium.h"
#include "model/equilibrium_solver.h"

namespace ballcloth::device {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

std::unique_ptr<PhysicsBall> makeBall(const PhysicsSettings& s = {},
                                      const Vector2d& z = Vector2d::Zero()) {
  PhysicsBallCreation c = PhysicsBall::create(model::Params{}, s, z);
  EXPECT_TRUE(c.ok()) << c.failure.message;
  return std::move(c.ball);
}

// The fingertips' path of the tests that move the ball: z1 and z2 on sinusoids of 6 mm, a
// quarter period apart, at 1 Hz.
Vector2d wiggle(double tS) {
  const double w = 2.0 * std::numbers::pi * tS;
  return {6.0 * std::sin(w), 6.0 * (1.0 - std::cos(w))};
}

TEST(PhysicsBall, AtLevelTheBallRestsAtTheCentre) {
  const auto ball = makeBall();
  ASSERT_TRUE(ball);
  EXPECT_EQ(ball->timeS(), 0.0);
  EXPECT_GT(ball->startSettleS(), 0.0);
  EXPECT_LE(ball->contactMm().norm(), 0.5);
  const model::Equilibrium eq = model::EquilibriumSolver(model::Params{}).solve({0, 0});
  // Lower than the model by the members' stretch and by the ball sinking between nodes.
  EXPECT_NEAR(ball->centreMm().z(), eq.xG.z(), 2.0);
  EXPECT_LE(ball->centreMm().head<2>().norm(), 0.5);
  EXPECT_LT(ball->maxStretchPct(), 2.0);
  EXPECT_TRUE(ball->orientation().isApprox(Eigen::Quaterniond::Identity()));
  EXPECT_LT(ball->velocityMmPerS().norm(), 0.05);
  // The nodes under the ball still tremble at a few tenths of a mm/s.
  EXPECT_LT(ball->slipMmPerS().norm(), 1.0);
  // At rest an accelerometer in the ball reads 1 g up.
  ASSERT_TRUE(ball->step(0.001, {0, 0}));
  EXPECT_NEAR((ball->specificForceBodyG() - Vector3d::UnitZ()).norm(), 0.0, 0.05);
  EXPECT_FALSE(ball->failure());
}

TEST(PhysicsBall, TheClothMeshHangsFromTheFingertips) {
  const model::Params p;
  const Vector2d z(6, -4);
  const auto ball = makeBall({}, z);
  ASSERT_TRUE(ball);
  const auto nodes = ball->nodePositionsMm();
  ASSERT_EQ(nodes.size(), ball->lattice().nodes().size());
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR((nodes[ball->lattice().corners()[i]] - model::anchorBase(p, i, z)).norm(), 0.0,
                1e-9);
  }
  // The cloth under the ball's lowest point is where contact() says, and no node is inside the
  // ball.
  const PhysicsContact c = ball->contact();
  ASSERT_TRUE(c.found);
  EXPECT_LT(std::abs(c.depthMm), 2.0);
  for (const Vector3d& node : nodes) EXPECT_GT((node - ball->centreMm()).norm(), p.R - 0.5);
}

TEST(PhysicsBall, TheSameInputsGiveTheSameTrajectoryBitForBit) {
  const auto a = makeBall();
  const auto b = makeBall();
  ASSERT_TRUE(a && b);
  for (int k = 1; k <= 300; ++k) {
    ASSERT_TRUE(a->step(0.001, wiggle(k * 0.001)));
    ASSERT_TRUE(b->step(0.001, wiggle(k * 0.001)));
  }
  EXPECT_EQ(a->centreMm(), b->centreMm());
  EXPECT_EQ(a->orientation().coeffs(), b->orientation().coeffs());
  EXPECT_EQ(a->omegaBase(), b->omegaBase());
  EXPECT_EQ(a->nodePositionsMm(), b->nodePositionsMm());
  EXPECT_EQ(a->contactMm(), b->contactMm());
}

TEST(PhysicsBall, IntegratingTheBaseFrameOmegaReproducesTheOrientation) {
  const auto ball = makeBall();
  ASSERT_TRUE(ball);
  const double h = ball->settings().timestepS;
  // One substep per step: the plant's semi-implicit Euler turns the ball by exp(omega h) over
  // each, with the omega it reports after the step.
  Eigen::Quaterniond integrated = ball->orientation();
  double turned = 0.0;
  for (int k = 1; k <= 600; ++k) {
    ASSERT_TRUE(ball->step(h, wiggle(k * h)));
    const Vector3d w = ball->omegaBase();
    turned += w.norm() * h;
    if (w.norm() > 0.0) {
      integrated = Eigen::Quaterniond(Eigen::AngleAxisd(w.norm() * h, w.normalized())) * integrated;
    }
  }
  EXPECT_GT(turned, 0.05) << "the ball must have rolled for the test to mean something";
  EXPECT_LT(integrated.angularDistance(ball->orientation()), 1e-9);
  // The body-frame rate is the same vector seen from the ball, and it differs from the base
  // frame's once the ball has turned.
  const Vector3d body = ball->omegaBody();
  EXPECT_NEAR((ball->orientation() * body - ball->omegaBase()).norm(), 0.0, 1e-12);
}

TEST(PhysicsBall, TimeAdvancesByWholeSubstepsWithoutDrift) {
  const auto ball = makeBall();
  ASSERT_TRUE(ball);
  const double h = ball->settings().timestepS;
  // Steps of 0.7 substeps: time follows their sum to within half a substep.
  for (int k = 1; k <= 50; ++k) {
    ASSERT_TRUE(ball->step(0.7 * h, {0, 0}));
    EXPECT_LE(std::abs(ball->timeS() - 0.7 * h * k), 0.5 * h + 1e-12) << k;
  }
}

TEST(PhysicsBall, RefusedInputChangesNothingAndTheBallGoesOn) {
  const auto ball = makeBall();
  ASSERT_TRUE(ball);
  const Vector3d before = ball->centreMm();
  EXPECT_FALSE(ball->step(std::nan(""), {0, 0}));
  ASSERT_TRUE(ball->failure());
  EXPECT_EQ(ball->failure()->kind, PhysicsFailureKind::kInvalidStep);
  EXPECT_FALSE(ball->step(-0.001, {0, 0}));
  EXPECT_FALSE(ball->step(0.001, {std::nan(""), 0.0}));
  EXPECT_FALSE(ball->broken());
  EXPECT_EQ(ball->centreMm(), before);
  EXPECT_EQ(ball->timeS(), 0.0);
  EXPECT_TRUE(ball->step(0.001, {0, 0}));
}

bool finite(const PhysicsBall& ball) {
  bool ok = ball.centreMm().allFinite() && ball.orientation().coeffs().allFinite() &&
            ball.omegaBase().allFinite() && ball.velocityMmPerS().allFinite() &&
            ball.accelerationMmPerS2().allFinite() && ball.contactMm().allFinite();
  for (const Vector3d& node : ball.nodePositionsMm()) ok = ok && node.allFinite();
  return ok;
}

TEST(PhysicsBall, ASettingThatBlowsUpIsNamedAndNothingIsNaN) {
  // In range each, but a 2 ms step with a single solver iteration cannot hold the light cloth.
  PhysicsSettings s;
  s.timestepS = 0.002;
  s.solverIterations = 1;
  const PhysicsBallCreation c = PhysicsBall::create(model::Params{}, s);
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.failure.kind, PhysicsFailureKind::kNotFinite);
  EXPECT_EQ(c.failure.setting, PhysicsSetting::kTimestep);
  EXPECT_NE(c.failure.message.find("blew up"), std::string::npos) << c.failure.message;
  EXPECT_NE(c.failure.message.find("timestep"), std::string::npos) << c.failure.message;
}

TEST(PhysicsBall, AJumpBeyondTheClothsReachBreaksThePlantButKeepsItsLastGoodState) {
  const auto ball = makeBall();
  ASSERT_TRUE(ball);
  for (int k = 1; k <= 20; ++k) ASSERT_TRUE(ball->step(0.001, wiggle(k * 0.001)));
  const Vector3d centre = ball->centreMm();
  const auto nodes = ball->nodePositionsMm();
  const double t = ball->timeS();
  // Fingertip 1 commanded 200 mm up in one step: the corner tears the cloth.
  EXPECT_FALSE(ball->step(0.001, {200.0, 0.0}));
  ASSERT_TRUE(ball->failure());
  EXPECT_TRUE(ball->broken());
  EXPECT_NE(ball->failure()->kind, PhysicsFailureKind::kInvalidStep);
  EXPECT_FALSE(ball->failure()->message.empty());
  EXPECT_TRUE(finite(*ball));
  EXPECT_EQ(ball->centreMm(), centre);
  EXPECT_EQ(ball->nodePositionsMm(), nodes);
  EXPECT_EQ(ball->timeS(), t);
  EXPECT_EQ(ball->fingertipsMm(), wiggle(20 * 0.001));
  // A broken plant stays broken, and says the same.
  const std::string message = ball->failure()->message;
  EXPECT_FALSE(ball->step(0.001, {0.0, 0.0}));
  EXPECT_EQ(ball->failure()->message, message);
  EXPECT_FALSE(ball->settle());
}

TEST(PhysicsBall, BadSettingsParamsAndStartsAreRefusedByName) {
  PhysicsSettings s;
  s.timestepS = 0.1;
  PhysicsBallCreation c = PhysicsBall::create(model::Params{}, s);
  EXPECT_FALSE(c.ok());
  EXPECT_EQ(c.failure.kind, PhysicsFailureKind::kInvalidSettings);
  EXPECT_EQ(c.failure.setting, PhysicsSetting::kTimestep);
  ASSERT_TRUE(c.failure.settingsProblem);
  EXPECT_EQ(c.failure.settingsProblem->value, 0.1);
  EXPECT_NE(c.failure.message.find("timestep"), std::string::npos) << c.failure.message;

  model::Params p;
  p.R = -3.0;
  c = PhysicsBall::create(p, {});
  EXPECT_EQ(c.failure.kind, PhysicsFailureKind::kInvalidParams);
  EXPECT_NE(c.failure.message.find("R (ball radius)"), std::string::npos) << c.failure.message;

  // Beyond the cloth's reach there is no equilibrium to start from.
  c = PhysicsBall::create(model::Params{}, {}, {150.0, -150.0});
  EXPECT_EQ(c.failure.kind, PhysicsFailureKind::kNoStartEquilibrium);
  EXPECT_TRUE(c.failure.why);
  EXPECT_NE(c.failure.message.find("no equilibrium"), std::string::npos) << c.failure.message;
}

}  // namespace
}  // namespace ballcloth::device
