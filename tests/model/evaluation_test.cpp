#include "model/evaluation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "model/rolling.h"

namespace ballcloth::model {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Evaluation, TrackingErrorIsTheMeanDistance) {
  const std::vector<Eigen::Vector2d> ref{{0, 0}, {1, 0}, {2, 2}};
  const std::vector<Eigen::Vector2d> est{{3, 4}, {1, 0}, {2, 1}};
  EXPECT_DOUBLE_EQ(trackingErrorMm(ref, est), (5.0 + 0.0 + 1.0) / 3.0);
  EXPECT_DOUBLE_EQ(trackingErrorMm(ref, ref), 0.0);
  EXPECT_THROW(trackingErrorMm(ref, {{0, 0}}), std::invalid_argument);
  EXPECT_THROW(trackingErrorMm({}, {}), std::invalid_argument);
}

TEST(Evaluation, NetRotationIsInTheBaseFrame) {
  const Eigen::Quaterniond start(Eigen::AngleAxisd(0.9, Eigen::Vector3d::UnitX()));
  const Eigen::Quaterniond spin(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()));
  const AxisAngle net = netRotation(start, spin * start);
  EXPECT_NEAR(net.angleRad, 0.4, 1e-14);
  EXPECT_LT((net.axis - Eigen::Vector3d::UnitZ()).norm(), 1e-14);
  EXPECT_NEAR(netRotation(start, start).angleRad, 0.0, 1e-15);
}

TEST(Evaluation, MeanSpinRate) {
  EXPECT_DOUBLE_EQ(meanSpinRateRadPerS(kPi / 3, 0.5, 1), kPi / 6);
  EXPECT_DOUBLE_EQ(meanSpinRateRadPerS(10 * kPi / 3, 0.5, 10), kPi / 6);
  EXPECT_THROW(meanSpinRateRadPerS(1.0, 0.0, 1), std::invalid_argument);
  EXPECT_THROW(meanSpinRateRadPerS(1.0, 0.5, 0), std::invalid_argument);
}

OrientationSeries circleSeries(double R, double C, double f, double seconds, double rateHz,
                               double t0 = 0.0) {
  OrientationSeries s;
  const int n = static_cast<int>(std::round(seconds * rateHz));
  for (int i = 0; i <= n; ++i) {
    const double t = t0 + i / rateHz;
    s.tS.push_back(t);
    s.Q.push_back(circleRollingOrientation(R, C, f, t));
  }
  return s;
}

TEST(Evaluation, SeriesInterpolatesBySlerp) {
  OrientationSeries s;
  s.tS = {0.0, 1.0, 3.0};
  s.Q = {Eigen::Quaterniond::Identity(),
         Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ())),
         Eigen::Quaterniond(Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitZ()))};
  EXPECT_LT(s.at(2.0).angularDistance(
                Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()))),
            1e-14);
  EXPECT_LT(s.at(0.0).angularDistance(s.Q[0]), 1e-15);
  EXPECT_LT(s.at(3.0).angularDistance(s.Q[2]), 1e-15);
  EXPECT_THROW(s.at(3.5), std::out_of_range);
  EXPECT_THROW(s.at(-0.1), std::out_of_range);
}

// The spin over N cycles of the planned circle, from the closed-form orientation sampled at the IMU
// rate: per cycle the model's dtheta about the tilted axis, accumulating past 180 deg.
TEST(Evaluation, SpinOverCyclesOfThePlannedCircle) {
  const double R = 30.0, f = 0.5;
  const double w = (30.0 * kPi / 180.0) / (2 * kPi * f);  // 30 deg/s target
  const double C = R * std::sqrt(w * w + 2 * w);
  const double dtheta = 2 * kPi * (std::hypot(C, R) / R - 1.0);  // = 60 deg
  ASSERT_NEAR(dtheta, kPi / 3, 1e-12);
  const int cycles = 10;
  const SpinEvaluation e = evaluateSpin(circleSeries(R, C, f, cycles / f, 50.0), f, cycles);
  EXPECT_NEAR(e.accumulatedAngleRad, cycles * dtheta, 1e-9);
  EXPECT_NEAR(e.meanSpinRateRadPerS, 30.0 * kPi / 180.0, 1e-10);
  EXPECT_NEAR(e.maxCycleAngleRad, dtheta, 1e-9);
  EXPECT_LT((e.accumulatedAxis - Eigen::Vector3d(C, 0, R).normalized()).norm(), 1e-9);
  // 600 deg net = 240 deg = 120 deg the other way round.
  EXPECT_NEAR(e.netAngleRad, 2 * kPi / 3, 1e-9);
  EXPECT_LT((e.netAxis + Eigen::Vector3d(C, 0, R).normalized()).norm(), 1e-9);
}

// Starting between samples and mid-revolution: the per-cycle axis is n_r(t0).
TEST(Evaluation, SpinFromAnyStartTime) {
  const double R = 30.0, C = 8.0, f = 0.5, t0 = 0.37;
  const OrientationSeries s = circleSeries(R, C, f, 8.0, 200.0);
  const SpinEvaluation e = evaluateSpin(s, f, 3, t0);
  const double dtheta = 2 * kPi * (std::hypot(C, R) / R - 1.0);
  EXPECT_NEAR(e.accumulatedAngleRad, 3 * dtheta, 1e-6);  // slerp between 5 ms samples
  const double th = 2 * kPi * f * t0;
  EXPECT_LT(
      (e.accumulatedAxis - Eigen::Vector3d(C * std::cos(th), -C * std::sin(th), R).normalized())
          .norm(),
      1e-5);
}

TEST(Evaluation, SpinRefusesBadRequests) {
  const OrientationSeries s = circleSeries(30.0, 5.0, 0.5, 4.0, 50.0);
  EXPECT_THROW(evaluateSpin(s, 0.0, 1), std::invalid_argument);
  EXPECT_THROW(evaluateSpin(s, 0.5, 0), std::invalid_argument);
  EXPECT_THROW(evaluateSpin(s, 0.5, 3), std::invalid_argument);  // needs 6 s, has 4
  EXPECT_THROW(evaluateSpin(s, 0.5, 1, -1.0), std::invalid_argument);
  OrientationSeries broken = s;
  broken.Q.pop_back();
  EXPECT_THROW(evaluateSpin(broken, 0.5, 1), std::invalid_argument);
  EXPECT_THROW(evaluateSpin(OrientationSeries{}, 0.5, 1), std::invalid_argument);
}

}  // namespace
}  // namespace ballcloth::model
