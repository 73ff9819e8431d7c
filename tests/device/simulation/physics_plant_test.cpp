#include "device/simulation/physics_plant.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "device/simulation/ball_simulator.h"
#include "device/simulation/quasi_static_ball.h"
#include "model/equilibrium.h"
#include "model/equilibrium_solver.h"

namespace ballcloth::device {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

TEST(PhysicsPlant, ItsTruthIsThePhysicsBallWithTheLatticeAsTheCloth) {
  const model::Params p;
  const Vector2d z(6, -4);
  PhysicsPlant plant(p, {}, z);
  const PlantTruth t = plant.truth();
  EXPECT_TRUE(t.hasPose);
  EXPECT_EQ(t.XcMm, plant.ball().contactMm());
  EXPECT_EQ(t.xGMm, plant.ball().centreMm());
  EXPECT_TRUE(t.Q.isApprox(Eigen::Quaterniond::Identity()));
  // The contact point is the physics' own, near the model's there (docs/model.md).
  const model::Equilibrium eq = model::EquilibriumSolver(p).solve(z);
  EXPECT_LT((t.XcMm - eq.Xc).norm(), 2.5);
  ASSERT_TRUE(t.cloth);
  const ClothLattice& lattice = plant.ball().lattice();
  ASSERT_EQ(t.cloth->nodesMm.size(), lattice.nodes().size());
  EXPECT_EQ(t.cloth->triangles, lattice.triangles());
  EXPECT_EQ(t.cloth->corners, lattice.corners());
  for (int i = 0; i < 3; ++i) {
    const Vector3d corner = t.cloth->nodesMm[t.cloth->corners[i]].cast<double>();
    EXPECT_NEAR((corner - model::anchorBase(p, i, z)).norm(), 0.0, 1e-3) << "corner " << i;
  }
  // The ball lies on the cloth: its lowest point within a few mm of the nodes' lowest height.
  float lowest = 1e9f;
  for (const auto& n : t.cloth->nodesMm) lowest = std::min(lowest, n.z());
  EXPECT_NEAR(t.xGMm.z() - p.R, lowest, 3.0);
}

TEST(PhysicsPlant, TheImuInItReadsTheBallsRotationAndOneGAtRest) {
  ImuModel imu;  // ideal: no noise, no bias
  BallSimulator sim(std::make_unique<PhysicsPlant>(model::Params{}, PhysicsSettings{}), imu);
  // At rest the accelerometer reads 1 g up and the gyro nothing.
  ASSERT_TRUE(sim.step(0.001, {0, 0}));
  ImuReading r = sim.readImu();
  EXPECT_NEAR((r.accG - Vector3d::UnitZ()).norm(), 0.0, 0.05);
  EXPECT_LT(r.gyroDps.norm(), 0.5);
  // Raising fingertip 1 rolls the ball: the gyro, integrated in the body frame, follows the
  // plant's orientation.
  Eigen::Quaterniond integrated = Eigen::Quaterniond::Identity();
  const double dt = 0.02;  // the IMU's 50 Hz
  for (int k = 1; k <= 25; ++k) {
    const double z1 = 8.0 * std::sin(0.5 * std::numbers::pi * std::min(1.0, k * dt / 0.4));
    for (int i = 0; i < 20; ++i) ASSERT_TRUE(sim.step(0.001, {z1, 0.0})) << sim.lastError();
    r = sim.readImu();
    const Vector3d turn = r.gyroDps * (std::numbers::pi / 180.0) * dt;
    if (turn.norm() > 0)
      integrated =
          integrated * Eigen::Quaterniond(Eigen::AngleAxisd(turn.norm(), turn.normalized()));
  }
  const double angle = Eigen::AngleAxisd(sim.orientation()).angle();
  EXPECT_GT(angle, 0.05);  // it rolled (about 8 mm over R = 30 mm of cloth motion)
  EXPECT_LT(Eigen::AngleAxisd(integrated.conjugate() * sim.orientation()).angle(),
            0.01 * angle + 1e-3);
  EXPECT_GT(sim.truth().XcMm.x(), 2.0);  // towards the raised fingertip's side, as the model
}

TEST(PhysicsPlant, ABlowUpIsAnErrorThatStopsThePlantNeverNaN) {
  PhysicsPlant plant(model::Params{}, {});
  ASSERT_TRUE(plant.step(0.001, {0.5, 0.0}));
  EXPECT_FALSE(plant.broken());
  EXPECT_TRUE(plant.lastError().empty());
  const PlantTruth before = plant.truth();
  // Fingertip 1 commanded 200 mm up in one step: the corner tears the cloth.
  EXPECT_FALSE(plant.step(0.001, {200.0, 0.0}));
  EXPECT_TRUE(plant.broken());
  EXPECT_NE(plant.lastError().find("physics"), std::string::npos) << plant.lastError();
  const PlantTruth after = plant.truth();
  EXPECT_EQ(after.XcMm, before.XcMm);
  EXPECT_EQ(after.xGMm, before.xGMm);
  EXPECT_TRUE(after.Q.coeffs().allFinite());
  for (const auto& n : after.cloth->nodesMm) EXPECT_TRUE(n.allFinite());
  EXPECT_TRUE(plant.specificForceBaseG().allFinite());
  EXPECT_FALSE(plant.step(0.001, {0.0, 0.0}));
  EXPECT_TRUE(plant.broken());

  // A refused input is not a failure of the plant.
  PhysicsPlant other(model::Params{}, {});
  EXPECT_FALSE(other.step(-1.0, {0.0, 0.0}));
  EXPECT_FALSE(other.broken());
  EXPECT_FALSE(other.lastError().empty());
  EXPECT_TRUE(other.step(0.001, {0.0, 0.0}));
  EXPECT_TRUE(other.lastError().empty());
}

TEST(PhysicsPlant, AStartItCannotMakeIsThrownWithItsReason) {
  PhysicsSettings s;
  s.timestepS = 0.1;
  try {
    PhysicsPlant plant(model::Params{}, s);
    FAIL() << "a timestep of 0.1 s started";
  } catch (const PhysicsStartFailure& e) {
    EXPECT_EQ(e.failure.setting, PhysicsSetting::kTimestep);
    EXPECT_NE(std::string(e.what()).find("timestep"), std::string::npos) << e.what();
  }
  EXPECT_THROW(PhysicsPlant(model::Params{}, {}, {150.0, -150.0}), NoStartEquilibrium);
}

}  // namespace
}  // namespace ballcloth::device
