// Orientation of the ball from its IMU: gyro integration with accelerometer tilt correction, a
// Mahony-style complementary filter on unit quaternions (docs/model.md section 5).
//
// Q maps body to base (model/orientation.h). The accelerometer of a ball at rest, or rolling
// quasi-statically, reads the specific force, i.e. "up" (0, 0, 1) g seen in the body frame. With
// the estimated up direction v = Q^-1 e_z and the measured a / |a|, the correction rate is
//
//     e = (a / |a|) x v,    omega = gyro + kP e + kI integral(e dt),    Q <- Q exp(omega dt)
//
// which turns Q about the horizontal until v lines up with a; the heading (rotation about the
// vertical) is not observable from gravity and is left to the gyro. With kP = kI = 0 the filter is
// exact gyro integration (constant rate over each sample period). Accelerometer readings whose norm
// is outside [minAccelG, maxAccelG] (shocks, free fall, a missing reading) are ignored for that
// step.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ballcloth::model {

struct OrientationEstimatorGains {
  double kP = 0.0;  // 1/s: tilt errors decay roughly as exp(-kP t)
  double kI = 0.0;  // 1/s^2: learns a constant gyro bias; 0 disables it
  double minAccelG = 0.5;
  double maxAccelG = 1.5;
};

class OrientationEstimator {
 public:
  // Throws std::invalid_argument for negative or non-finite gains or an empty accelerometer window.
  explicit OrientationEstimator(const OrientationEstimatorGains& gains = {},
                                const Eigen::Quaterniond& Q0 = Eigen::Quaterniond::Identity());

  // One IMU sample: gyro (body, rad/s), accelerometer (body, g), the sample period dt (s, > 0).
  // Returns false (and changes nothing) for a non-finite sample or dt <= 0.
  bool update(const Eigen::Vector3d& gyroBodyRadPerS, const Eigen::Vector3d& accelBodyG,
              double dtS);
  // A gyro-only step (no accelerometer in this sample).
  bool update(const Eigen::Vector3d& gyroBodyRadPerS, double dtS);

  const Eigen::Quaterniond& orientation() const { return Q_; }
  // The ball's base-frame angular velocity over the last update, rad/s: the gyro less the bias
  // estimate, rotated by the orientation at the start of that step. The proportional tilt
  // correction is left out: it fixes the estimate, it is not motion of the ball.
  const Eigen::Vector3d& lastOmegaBase() const { return omegaBase_; }
  // The filter's current estimate of the gyro bias (body, rad/s): the negated integral term.
  Eigen::Vector3d gyroBiasEstimate() const { return -integral_; }
  // Angle between the estimated and the measured up direction at the last accepted accel, rad.
  double lastTiltErrorRad() const { return tiltErrorRad_; }

  void reset(const Eigen::Quaterniond& Q0 = Eigen::Quaterniond::Identity());

 private:
  OrientationEstimatorGains gains_;
  Eigen::Quaterniond Q_;
  Eigen::Vector3d integral_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d omegaBase_ = Eigen::Vector3d::Zero();
  double tiltErrorRad_ = 0.0;
};

}  // namespace ballcloth::model
