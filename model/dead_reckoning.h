// Dead reckoning of the contact point from the ball's gyro (docs/model.md section 5):
//
//     omegaBase = Q(t) gyroBody,    Xce(t + dt) = Xce(t) + R dt (omega_y, -omega_x)
//
// with Q from an OrientationEstimator (gain 0: pure gyro integration), Xce(0) = 0 by default.
// device::BallEstimator feeds it one IMU sample at a time, for the runs and for the views.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "model/orientation_estimator.h"

namespace ballcloth::model {

class DeadReckoner {
 public:
  // Throws std::invalid_argument when R is not positive and finite (or the gains are invalid).
  explicit DeadReckoner(double R, const OrientationEstimatorGains& gains = {},
                        const Eigen::Quaterniond& Q0 = Eigen::Quaterniond::Identity(),
                        const Eigen::Vector2d& Xce0Mm = Eigen::Vector2d::Zero());

  // One IMU sample held over dt: gyro body rad/s, accelerometer body g. Returns false and changes
  // nothing for a non-finite sample or dt <= 0.
  bool update(const Eigen::Vector3d& gyroBodyRadPerS, const Eigen::Vector3d& accelBodyG,
              double dtS);
  bool update(const Eigen::Vector3d& gyroBodyRadPerS, double dtS);

  const Eigen::Vector2d& contactEstimate() const { return Xce_; }  // Xce, mm
  const Eigen::Quaterniond& orientation() const { return estimator_.orientation(); }
  const OrientationEstimator& estimator() const { return estimator_; }

 private:
  double R_;
  OrientationEstimator estimator_;
  Eigen::Vector2d Xce_;
};

}  // namespace ballcloth::model
