// The ball's orientation as a unit quaternion and its exact per-step integration (docs/model.md
// section 5).
//
// Convention used everywhere in ballcloth: Q maps ball-body vectors to the base frame Σ,
// v_base = Q v_body, so omegaBase = Q omegaBody and
//
//     dQ/dt = [omegaBase]x Q = Q [omegaBody]x.
//
// With omega constant over a step of length dt the solution is exact:
//     Q(t + dt) = exp(omegaBase dt) Q(t) = Q(t) exp(omegaBody dt),
// where exp maps a rotation vector (axis * angle) to the quaternion (cos(angle/2), axis
// sin(angle/2)). Every step renormalises, so the quaternion stays unit over millions of steps.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ballcloth::model {

// A rotation by angleRad about the unit vector axis (right-handed).
struct AxisAngle {
  Eigen::Vector3d axis{0.0, 0.0, 1.0};
  double angleRad = 0.0;
};

// exp: rotation vector (rad) -> unit quaternion. Accurate down to zero angle (Taylor series there).
Eigen::Quaterniond quaternionFromRotationVector(const Eigen::Vector3d& rotationVectorRad);
// log: unit quaternion -> rotation vector with angle in [0, pi]; q and -q give the same answer.
Eigen::Vector3d rotationVectorFromQuaternion(const Eigen::Quaterniond& q);
// The same as log, split: angle in [0, pi]; for angle 0 the axis is +z.
AxisAngle axisAngleFromQuaternion(const Eigen::Quaterniond& q);

// Roll, pitch, yaw (rad) of Q the way the IMU reports them: Z-Y-X Tait-Bryan angles,
// Q = Rz(yaw) Ry(pitch) Rx(roll), with pitch in [-pi/2, pi/2] and roll and yaw in (-pi, pi]. A
// small rotation of either sign about one axis reads as that small angle (Eigen's eulerAngles(2, 1,
// 0) puts the first angle in [0, pi] and so reads a small negative yaw as the equivalent (roll +
// pi, pi - pitch, yaw + pi)). At pitch = +-pi/2 only yaw - roll (pitch up) or yaw + roll (pitch
// down) is defined; roll is 0 there.
Eigen::Vector3d rollPitchYawFromQuaternion(const Eigen::Quaterniond& Q);
// The inverse: Rz(yaw) Ry(pitch) Rx(roll) for any angles (rad).
Eigen::Quaterniond quaternionFromRollPitchYaw(const Eigen::Vector3d& rollPitchYawRad);

// One exact step with the base-frame angular velocity held constant (rad/s): exp(omega dt) Q.
Eigen::Quaterniond stepWithBaseOmega(const Eigen::Quaterniond& Q, const Eigen::Vector3d& omegaBase,
                                     double dtS);
// One exact step with the body-frame angular velocity (a gyro reading, rad/s) held constant:
// Q exp(omega dt).
Eigen::Quaterniond stepWithBodyOmega(const Eigen::Quaterniond& Q, const Eigen::Vector3d& omegaBody,
                                     double dtS);

}  // namespace ballcloth::model
