// The resolution of the simulated IMU's readings. The real sensor (a WitMotion) sends each axis as
// an int16 over a full scale, so the simulated ball's IMU reads no finer: each reading is rounded
// to that step and saturated at the full scale, in the in-process simulated hand as on
// ballcloth-sim's wire. The driver's own constants are device/witmotion/frame.h's, a layer the
// simulation may not include (a plant knows no driver);
// tests/device/simulation/imu_resolution_test.cpp holds the two equal.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace ballcloth::device {

inline constexpr double kSimulatedAccFullScaleG = 16.0;
inline constexpr double kSimulatedGyroFullScaleDps = 2000.0;
inline constexpr double kSimulatedAngleFullScaleDeg = 180.0;
inline constexpr double kSimulatedImuSteps = 32768.0;  // an int16's half range

// v as the sensor carries it: each axis rounded to fullScale / 32768 and held within
// [-32768, 32767] steps; a NaN reads 0, as the sensor's frame cannot carry one.
inline Eigen::Vector3d asImuCarries(const Eigen::Vector3d& v, double fullScale) {
  Eigen::Vector3d r;
  for (int i = 0; i < 3; ++i) {
    double steps = std::round(v[i] / fullScale * kSimulatedImuSteps);
    if (!(steps == steps)) steps = 0.0;
    steps = std::clamp(steps, -kSimulatedImuSteps, kSimulatedImuSteps - 1.0);
    r[i] = steps * (fullScale / kSimulatedImuSteps);
  }
  return r;
}

}  // namespace ballcloth::device
