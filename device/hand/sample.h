// One timestamped sample from a hand: what was commanded, what the servos and the IMU report, and
// nothing else. A simulated plant's truth travels beside it (plant_truth.h), never in it, so the
// controllers and estimators that take a Sample see what a real bench gives them.
#pragma once

#include <Eigen/Core>

namespace ballcloth::device {

struct Sample {
  double tS = 0.0;                   // hand time since connect (simulated time for simulated hands)
  Eigen::Vector2d zCmdMm{0, 0};      // commanded fingertip heights after safety limits
  Eigen::Vector2d zMm{0, 0};         // measured fingertip heights
  Eigen::Vector3d gyroDps{0, 0, 0};  // IMU angular velocity, ball body frame, deg/s
  Eigen::Vector3d accG{0, 0, 0};     // IMU acceleration, body frame, g
  Eigen::Vector3d anglesDeg{0, 0, 0};  // IMU's own roll, pitch, yaw, deg
  bool hasImu = false;                 // false when the sample carries servo data only
  // The IMU's readings as it sent them, when gyroDps and accG are corrected (imu_correction.h).
  bool hasRawImu = false;
  Eigen::Vector3d gyroRawDps{0, 0, 0};
  Eigen::Vector3d accRawG{0, 0, 0};
};

}  // namespace ballcloth::device
