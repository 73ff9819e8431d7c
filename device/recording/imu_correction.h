// The correction of the IMU's readings for how it sits in the ball (docs/hardware.md section 6.6):
// the gyro bias measured at rest is taken off, then the sensor's mounting tilt (roll, pitch against
// the ball's frame, measured by the accelerometer at rest) is turned out, so the gyro and the
// accelerometer read in the ball's frame and dead reckoning starts from rest. The sensor's own
// angles are left as it sends them. The serial hand applies it to every sample and keeps the raw
// readings beside.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "device/recording/sample.h"

namespace ballcloth::device {

struct ImuCorrection {
  Eigen::Vector3d gyroBiasDps{0, 0, 0};  // sensor frame
  double mountRollDeg = 0.0;             // the sensor's tilt in the ball, Z-Y-X as the IMU's angles
  double mountPitchDeg = 0.0;

  bool isIdentity() const;
  // Sensor frame -> ball frame.
  Eigen::Quaterniond mounting() const;

  friend bool operator==(const ImuCorrection&, const ImuCorrection&) = default;
};

// A message naming the field that is not a finite number (bias below 2000 deg/s, tilt within
// +-90 deg), or nothing.
std::optional<std::string> validate(const ImuCorrection& c);

// Keeps s's gyro and acceleration as its raw readings and replaces them with the corrected ones.
void applyImuCorrection(const ImuCorrection& c, Sample& s);

// c followed by a further gyro bias taken off in the ball's frame, as one correction: the bias an
// identification measured on readings that c had already corrected (device/run/identified_model.h).
// M (raw - b) - b_ball = M (raw - (b + M^-1 b_ball)), M the mounting.
ImuCorrection withBallFrameGyroBias(const ImuCorrection& c, const Eigen::Vector3d& ballBiasDps);

}  // namespace ballcloth::device
