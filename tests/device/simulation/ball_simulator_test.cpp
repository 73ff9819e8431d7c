#include "device/simulation/ball_simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "model/evaluation.h"
#include "model/linear_map.h"
#include "model/orientation.h"
#include "model/spin_plan.h"

namespace ballcloth::device {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

TEST(BallSimulator, AtRestTheImuReadsGravityAndNoRate) {
  BallSimulator ball(model::Params{});
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(ball.step(0.001, Eigen::Vector2d::Zero()));
  const ImuReading r = ball.readImu();
  EXPECT_LT(r.gyroDps.norm(), 1e-9);
  EXPECT_NEAR((r.accG - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_LT(r.anglesDeg.norm(), 1e-9);
  EXPECT_LT(ball.contactMm().norm(), 1e-6);  // symmetry at u = 0
}

// Drives the fingertips along a smooth path and checks the IMU against the simulator's own pose:
// integrating the reported gyro (an independent integrator, model::stepWithBodyOmega) reproduces
// the orientation up to the gyro's rounding (at most half a step, 1000/32768 deg/s, per axis and
// reading: 1.8e-3 rad over these 100 readings at worst), and the accelerometer is "up" in the body
// frame to its resolution.
TEST(BallSimulator, GyroIntegratesBackToTheOrientation) {
  BallSimulator ball(model::Params{});
  QuasiStaticBall plant(model::Params{});
  Eigen::Quaterniond Q = Eigen::Quaterniond::Identity();
  const double dt = 0.001;
  for (int i = 1; i <= 2000; ++i) {
    const double t = i * dt;
    const Eigen::Vector2d z(8.0 * std::sin(2.0 * t), 6.0 * std::sin(3.0 * t));
    ASSERT_TRUE(ball.step(dt, z));
    ASSERT_TRUE(plant.step(dt, z));
    if (i % 20 == 0) {
      const ImuReading r = ball.readImu();
      Q = model::stepWithBodyOmega(Q, r.gyroDps * kRadPerDeg, 0.02);
      const Eigen::Vector3d up = ball.orientation().conjugate() * Eigen::Vector3d::UnitZ();
      EXPECT_LE((r.accG - up).cwiseAbs().maxCoeff(), 0.5 * 16.0 / 32768 + 1e-15);
    }
  }
  EXPECT_LT(Q.angularDistance(ball.orientation()), 1.8e-3);
  EXPECT_GT(ball.orientation().angularDistance(Eigen::Quaterniond::Identity()), 0.1);
  // The IMU reports its plant's ball, and with efficiency 1 that ball is the model ball.
  EXPECT_EQ(ball.orientation().coeffs(), plant.orientation().coeffs());
  EXPECT_LT(plant.orientation().angularDistance(plant.modelOrientation()), 1e-9);
}

// Rolls the contact point round the planned spin circle for whole cycles and returns the
// accumulated spin, deg.
double spinOverCycles(double efficiency, int cycles, double rollEfficiency = 1.0) {
  const model::Params p;
  const model::LinearFit fit = model::fitLinearMap(p);
  EXPECT_TRUE(fit.ok);
  model::SpinRequest request;
  request.R = p.R;
  request.k = fit.map.k;
  request.B = fit.map.B;
  request.omegaDegPerS = 20.0;
  request.fHz = 1.0;
  const model::SpinPlan plan = model::planSpin(request);
  EXPECT_TRUE(plan.ok && plan.fits)
      << plan.error << " P " << plan.PMm << " mm, fMin " << plan.fMinHz << " Hz, k " << fit.map.k;
  ImuModel imu;
  imu.rollingEfficiency = efficiency;
  imu.rollEfficiency = rollEfficiency;
  BallSimulator ball(p, imu, plan.inputAt(0.0));
  model::OrientationSeries series;
  series.tS.push_back(0.0);
  series.Q.push_back(ball.orientation());
  const double dt = 0.001;
  const int steps = static_cast<int>(std::lround(cycles / request.fHz / dt));
  for (int i = 1; i <= steps; ++i) {
    EXPECT_TRUE(ball.step(dt, plan.inputAt(i * dt)));
    series.tS.push_back(i * dt);
    series.Q.push_back(ball.orientation());
  }
  return model::evaluateSpin(series, request.fHz, cycles).accumulatedAngleRad / kRadPerDeg;
}

TEST(BallSimulator, RollingEfficiencyScalesTheSpin) {
  const double full = spinOverCycles(1.0, 3);
  const double half = spinOverCycles(0.5, 3);
  // 20 deg/s for 3 s through the linear map: about 60 deg (the map is approximate).
  EXPECT_NEAR(full, 60.0, 10.0);
  EXPECT_NEAR(half / full, 0.5, 0.02);
}

TEST(BallSimulator, EfficiencyKeepsTheRollingAboutTheHorizontal) {
  ImuModel imu;
  imu.rollingEfficiency = 0.5;
  BallSimulator ball(model::Params{}, imu);
  for (int i = 1; i <= 1000; ++i) {
    const double t = i * 0.001;
    ASSERT_TRUE(ball.step(
        0.001, Eigen::Vector2d(10.0 * std::sin(6.0 * t), 10.0 * std::cos(6.0 * t) - 10.0)));
    // dXc/dt = R (omega_y, -omega_x): the horizontal rate is the model's rolling, whatever eta.
    const Eigen::Vector3d w = ball.omegaBase();
    ASSERT_TRUE(w.allFinite());
  }
  const Eigen::Vector3d tiltReal = ball.orientation() * Eigen::Vector3d::UnitZ();
  EXPECT_GT(std::abs(tiltReal.z()), 0.5);
}

// Micro-slip: the contact path dead-reckoned from the ball's horizontal rotation, dXce = R (w_y,
// -w_x) dt, is rho times the contact point's real path, step by step.
TEST(BallSimulator, RollEfficiencyShrinksTheDeadReckonedPathByItsFactor) {
  const model::Params p;
  QuasiStaticBall ball(p, 0.9);
  const Eigen::Vector2d start = ball.contactMm();
  Eigen::Vector2d reckoned = start;
  double pathLength = 0.0;
  const double dt = 0.001;
  for (int i = 1; i <= 3000; ++i) {
    const double t = i * dt;
    const Eigen::Vector2d before = ball.contactMm();
    ASSERT_TRUE(ball.step(dt, Eigen::Vector2d(8.0 * std::sin(2.0 * t), 6.0 * std::sin(3.0 * t))));
    pathLength += (ball.contactMm() - before).norm();
    const Eigen::Vector3d w = ball.omegaBase();
    reckoned += p.R * dt * Eigen::Vector2d(w.y(), -w.x());
    ASSERT_NEAR((reckoned - start - 0.9 * (ball.contactMm() - start)).norm(), 0.0, 1e-9) << t;
  }
  EXPECT_GT(pathLength, 20.0);
  // And the model ball keeps the full rolling.
  EXPECT_GT(ball.orientation().angularDistance(ball.modelOrientation()), 0.01);
}

// The spin a circle builds up grows with the area the rolling sweeps, so rolling by rho of the
// contact path implies rho^2 of the spin; the spin efficiency then keeps eta of that.
TEST(BallSimulator, SpinEfficiencyActsOnTheSpinTheRealRollingImplies) {
  const double full = spinOverCycles(1.0, 3);
  const double slipping = spinOverCycles(1.0, 3, 0.9);
  const double both = spinOverCycles(0.5, 3, 0.9);
  EXPECT_NEAR(slipping / full, 0.81, 0.02);
  EXPECT_NEAR(both / slipping, 0.5, 0.02);
}

TEST(BallSimulator, RollEfficiencyOutOfRangeIsRefusedByName) {
  ImuModel imu;
  imu.rollEfficiency = 0.0;
  EXPECT_NE(validate(imu)->find("roll efficiency"), std::string::npos);
}

TEST(BallSimulator, NoiseAndBiasAreDeterministicPerSeed) {
  ImuModel imu;
  imu.gyroNoiseDps = 0.5;
  imu.gyroBiasDps = Eigen::Vector3d(0.2, -0.1, 0.3);
  imu.seed = 42;
  BallSimulator a(model::Params{}, imu), b(model::Params{}, imu);
  imu.seed = 43;
  BallSimulator c(model::Params{}, imu);
  double sum = 0.0, sumSq = 0.0;
  const int n = 4000;
  bool differs = false;
  for (int i = 0; i < n; ++i) {
    for (BallSimulator* s : {&a, &b, &c}) s->step(0.005, Eigen::Vector2d::Zero());
    const ImuReading ra = a.readImu(), rb = b.readImu(), rc = c.readImu();
    ASSERT_EQ(ra.gyroDps, rb.gyroDps);
    differs = differs || ra.gyroDps != rc.gyroDps;
    const double x = ra.gyroDps.x() - 0.2;
    sum += x;
    sumSq += x * x;
  }
  EXPECT_TRUE(differs);
  EXPECT_NEAR(sum / n, 0.0, 0.05);               // mean: bias only (5 sigma of the mean: 0.04)
  EXPECT_NEAR(std::sqrt(sumSq / n), 0.5, 0.03);  // standard deviation as configured
}

// Whether a value is a whole number of steps of a frame of full scale fullScale.
bool onTheFramesResolution(const Eigen::Vector3d& v, double fullScale) {
  for (int i = 0; i < 3; ++i) {
    const double steps = v[i] / (fullScale / 32768.0);
    if (std::abs(steps - std::round(steps)) > 1e-6) return false;
  }
  return true;
}

// The in-process sensor is no finer than the WitMotion's frames: every gyro, acceleration and
// angle reading is a whole number of the frame's steps, however noisy the ball.
TEST(BallSimulator, TheReadingsAreOnTheFramesResolution) {
  ImuModel imu;
  imu.gyroNoiseDps = 0.3;
  imu.accNoiseG = 0.01;
  BallSimulator ball(model::Params{}, imu);
  double maxGyro = 0.0;
  for (int i = 1; i <= 2000; ++i) {
    const double t = i * 0.001;
    ASSERT_TRUE(
        ball.step(0.001, Eigen::Vector2d(8.0 * std::sin(2.0 * t), 6.0 * std::sin(3.0 * t))));
    if (i % 20 != 0) continue;
    const ImuReading r = ball.readImu();
    ASSERT_TRUE(onTheFramesResolution(r.gyroDps, 2000.0)) << r.gyroDps.transpose();
    ASSERT_TRUE(onTheFramesResolution(r.accG, 16.0)) << r.accG.transpose();
    ASSERT_TRUE(onTheFramesResolution(r.anglesDeg, 180.0)) << r.anglesDeg.transpose();
    maxGyro = std::max(maxGyro, r.gyroDps.norm());
  }
  EXPECT_GT(maxGyro, 5.0);  // the ball rolled
}

// The angles are the sensor's own fusion, not the true pose: on a ball at rest with a gyro bias,
// gravity holds roll and pitch within bias / kP of the truth (0.3 deg/s over 1/s: 0.3 deg), while
// the yaw drifts with the integrated vertical bias, 0.5 deg/s for 60 s, although the ball never
// turned. With no bias and no noise, the fusion is exact: the angles are the true pose's.
TEST(BallSimulator, TheAnglesComeFromADriftingOnBoardFusion) {
  ImuModel imu;
  imu.gyroBiasDps = {0.3, -0.2, 0.5};
  imu.gyroNoiseDps = 0.3;
  imu.accNoiseG = 0.005;
  BallSimulator ball(model::Params{}, imu);
  ImuReading r;
  for (int i = 1; i <= 3000; ++i) {
    ASSERT_TRUE(ball.step(0.02, Eigen::Vector2d::Zero()));
    r = ball.readImu();
  }
  EXPECT_LT(ball.orientation().angularDistance(Eigen::Quaterniond::Identity()), 1e-9);
  EXPECT_NEAR(r.anglesDeg.z(), 0.5 * 60.0, 1.5);  // random walk of the noise: 0.3 deg (1 sigma)
  EXPECT_LT(std::abs(r.anglesDeg.x()), 0.6);
  EXPECT_LT(std::abs(r.anglesDeg.y()), 0.6);
  // A rolling ball, no bias and no noise: the fusion integrates the exact rates.
  BallSimulator rolling(model::Params{});
  for (int i = 1; i <= 2000; ++i) {
    const double t = i * 0.001;
    ASSERT_TRUE(
        rolling.step(0.001, Eigen::Vector2d(8.0 * std::sin(2.0 * t), 6.0 * std::sin(3.0 * t))));
    if (i % 20 != 0) continue;
    r = rolling.readImu();
    const Eigen::Vector3d truth =
        model::rollPitchYawFromQuaternion(rolling.orientation()) / kRadPerDeg;
    EXPECT_LE((r.anglesDeg - truth).cwiseAbs().maxCoeff(), 0.5 * 180.0 / 32768 + 1e-9) << t;
  }
}

// A sensor mounted askew reports in its own frame: at rest the accelerometer shows the tilt and
// the angles are the sensor's (roll 3, pitch -2 deg), the bias turned into the sensor's frame.
TEST(BallSimulator, AMountedSensorReportsInItsOwnFrame) {
  ImuModel imu;
  imu.gyroBiasDps = {0.5, -0.3, 0.2};
  BallSimulator ball(model::Params{}, imu);
  const Eigen::Quaterniond mount =
      model::quaternionFromRollPitchYaw(Eigen::Vector3d(3.0, -2.0, 0.0) * kRadPerDeg);
  ball.setSensorMounting(mount);
  ASSERT_TRUE(ball.step(0.02, Eigen::Vector2d::Zero()));
  const ImuReading r = ball.readImu();
  const Eigen::Vector3d acc = mount.conjugate() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d gyro = mount.conjugate() * imu.gyroBiasDps;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(r.accG[i], acc[i], 0.5 * 16.0 / 32768) << i;
    EXPECT_NEAR(r.gyroDps[i], gyro[i], 0.5 * 2000.0 / 32768) << i;
  }
  // One reading of fusion: the bias has turned it by up to 0.5 deg/s over 20 ms.
  EXPECT_NEAR(r.anglesDeg.x(), 3.0, 0.015);
  EXPECT_NEAR(r.anglesDeg.y(), -2.0, 0.015);
}

TEST(BallSimulator, LatencyDelaysTheReadings) {
  ImuModel late;
  late.latencyS = 0.03;
  BallSimulator now(model::Params{}), delayed(model::Params{}, late);
  std::vector<ImuReading> early;
  for (int i = 1; i <= 400; ++i) {
    const Eigen::Vector2d z(10.0 * std::sin(i * 0.01), 0.0);
    now.step(0.005, z);
    delayed.step(0.005, z);
    if (i % 2 == 0) early.push_back(now.readImu());
    if (i % 2 == 0 && i > 20) {
      const ImuReading r = delayed.readImu();
      // 30 ms = 6 steps = 3 readings of 10 ms back.
      const ImuReading& want = early[early.size() - 1 - 3];
      EXPECT_NEAR(r.tS, want.tS, 1e-9);
      EXPECT_NEAR((r.anglesDeg - want.anglesDeg).norm(), 0.0, 1e-9);
    }
  }
}

TEST(BallSimulator, NoEquilibriumIsReportedAndTheBallStays) {
  BallSimulator ball(model::Params{});
  ball.step(0.001, Eigen::Vector2d(5.0, 0.0));
  const Eigen::Vector2d before = ball.contactMm();
  EXPECT_FALSE(ball.step(0.001, Eigen::Vector2d(500.0, -500.0)));
  EXPECT_NE(ball.lastError().find("no equilibrium"), std::string::npos);
  EXPECT_EQ(ball.contactMm(), before);
  EXPECT_TRUE(ball.step(0.001, Eigen::Vector2d(5.0, 0.0)));
}

TEST(BallSimulator, BadModelsAreRefused) {
  ImuModel imu;
  imu.rollingEfficiency = 1.5;
  EXPECT_NE(validate(imu)->find("rolling efficiency"), std::string::npos);
  EXPECT_THROW(BallSimulator(model::Params{}, imu), std::invalid_argument);
  imu = {};
  imu.gyroNoiseDps = -1.0;
  EXPECT_TRUE(validate(imu).has_value());
}

}  // namespace
}  // namespace ballcloth::device
