#include "device/witmotion/gyro_bias.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace ballcloth::device::wit {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

std::string fixed(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

Tilt tiltFromGravity(const Eigen::Vector3d& a) {
  return {std::atan2(a.y(), a.z()) * kDegPerRad,
          std::atan2(-a.x(), std::hypot(a.y(), a.z())) * kDegPerRad};
}

RestResult analyseRest(std::span<const RestReading> readings, double startS, double endS,
                       const RestLimits& limits) {
  RestResult r;
  r.samples = static_cast<int>(readings.size());
  // Silence first: a stopped IMU explains too few readings better than "too few" does.
  double previous = startS;
  for (const RestReading& x : readings) {
    if (x.tS - previous > limits.maxGapS) {
      r.problem = RestProblem::kStopped;
      r.problemValue = x.tS - previous;
      r.error = "the IMU stopped sending for " + fixed(x.tS - previous, 2) + " s at " +
                fixed(previous - startS, 2) + " s into the measurement (limit " +
                fixed(limits.maxGapS, 2) + " s): check its power and its link, then measure again";
      return r;
    }
    previous = x.tS;
  }
  if (endS - previous > limits.maxGapS) {
    r.problem = RestProblem::kStopped;
    r.problemValue = endS - previous;
    r.error = "the IMU stopped sending " + fixed(previous - startS, 2) + " s into the measurement (" +
              std::to_string(readings.size()) +
              " readings): check its power and its link, then measure again";
    return r;
  }
  if (r.samples < limits.minReadings) {
    r.problem = RestProblem::kTooFew;
    r.problemValue = r.samples;
    r.error = "only " + std::to_string(r.samples) + " IMU readings in " + fixed(endS - startS, 2) +
              " s (at least " + std::to_string(limits.minReadings) +
              " needed): measure for longer or raise the output rate";
    return r;
  }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d accSum = Eigen::Vector3d::Zero();
  for (const RestReading& x : readings) {
    sum += x.gyroDps;
    accSum += x.accG;
  }
  const double n = r.samples;
  r.biasDps = sum / n;
  r.meanAccG = accSum / n;
  Eigen::Vector3d sq = Eigen::Vector3d::Zero();
  double worstGyro = 0.0;
  double worstTiltDeg = 0.0;
  const Eigen::Vector3d down = r.meanAccG.normalized();
  for (const RestReading& x : readings) {
    const Eigen::Vector3d d = x.gyroDps - r.biasDps;
    sq += d.cwiseProduct(d);
    worstGyro = std::max(worstGyro, d.cwiseAbs().maxCoeff());
    if (x.accG.norm() > 0.0) {
      const double c = std::clamp(x.accG.normalized().dot(down), -1.0, 1.0);
      worstTiltDeg = std::max(worstTiltDeg, std::acos(c) * kDegPerRad);
    }
  }
  r.stdDps = (sq / std::max(1.0, n - 1.0)).cwiseSqrt();
  r.tilt = tiltFromGravity(r.meanAccG);
  if (worstGyro > limits.maxGyroDeviationDps) {
    r.problem = RestProblem::kMoved;
    r.problemValue = worstGyro;
    r.error = "the ball moved during the measurement: a gyro reading was " + fixed(worstGyro, 2) +
              " deg/s from the mean (limit " + fixed(limits.maxGyroDeviationDps, 2) +
              " deg/s); leave the ball and the fingertips still and measure again";
  } else if (worstTiltDeg > limits.maxTiltChangeDeg) {
    r.problem = RestProblem::kMoved;
    r.problemValue = worstTiltDeg;
    r.error = "the ball moved during the measurement: gravity turned by " + fixed(worstTiltDeg, 2) +
              " deg in the sensor frame (limit " + fixed(limits.maxTiltChangeDeg, 2) +
              " deg); leave the ball and the fingertips still and measure again";
  }
  return r;
}

}  // namespace ballcloth::device::wit
