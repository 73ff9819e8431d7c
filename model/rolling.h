// The rolling constraint (docs/model.md section 5): the ball rolls without slipping at its lowest
// point, with no spin about the vertical (omega_z = 0):
//
//     dXc/dt = R (omega_y, -omega_x)    <=>    omega = (-dYc/dt / R, dXc/dt / R, 0)
//
// omega is the ball's angular velocity in the base frame Σ, in rad/s; Xc in mm, R in mm.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>

namespace ballcloth::model {

// omega (base, rad/s) that rolls the contact point at velocity XcDot (mm/s) on a ball of radius R.
Eigen::Vector3d omegaFromContactVelocity(const Eigen::Vector2d& XcDotMmPerS, double R);
// The contact point velocity (mm/s) that omega (base, rad/s) produces; omega_z does not move it.
Eigen::Vector2d contactVelocityFromOmega(const Eigen::Vector3d& omegaBase, double R);
// The rotation vector (base, rad) of rolling the contact point by dXc along a straight segment:
// (-dYc, dXc, 0) / R. Exact for that segment; for a curved path it makes the per-step integration
// second order in the step (the step's mean angular velocity, not a sampled one).
Eigen::Vector3d rollingRotationVector(const Eigen::Vector2d& dXcMm, double R);

// A ball that rolls on the cloth as its contact point moves: the planned side of the constraint
// (planned Xc -> orientation) and the simulated hand's ball. Not thread-safe.
class RollingBall {
 public:
  // Throws std::invalid_argument when R is not positive and finite.
  explicit RollingBall(double R, const Eigen::Vector2d& XcMm = Eigen::Vector2d::Zero(),
                       const Eigen::Quaterniond& Q = Eigen::Quaterniond::Identity());

  // Rolls the contact point to XcMm along a straight segment and returns the rotation vector of the
  // step (base, rad); divide it by the step's dt for the step's (constant) base angular velocity.
  Eigen::Vector3d rollTo(const Eigen::Vector2d& XcMm);

  double radius() const { return R_; }
  const Eigen::Vector2d& contact() const { return Xc_; }
  // Body -> base (see model/orientation.h).
  const Eigen::Quaterniond& orientation() const { return Q_; }

 private:
  double R_;
  Eigen::Vector2d Xc_;
  Eigen::Quaterniond Q_;
};

// Integrates the orientation along a planned contact path Xc(t), t0 -> t1 in `steps` equal steps of
// straight rolling (rollTo). Global error O(dt^2). Throws std::invalid_argument on steps < 1,
// R <= 0 or a non-finite time span.
Eigen::Quaterniond integrateRolling(const std::function<Eigen::Vector2d(double tS)>& XcMm, double R,
                                    double t0S, double t1S, int steps,
                                    const Eigen::Quaterniond& Q0 = Eigen::Quaterniond::Identity());

// Closed-form orientation (Q(0) = identity) of a ball of radius R rolled round the clockwise circle
// Xc(t) = (C cos 2 pi f t, -C sin 2 pi f t) of docs/model.md section 6. Seen in the frame that
// turns with the contact point, omega is constant, so
//     Q(t) = Rz(-2 pi f t) exp(t (2 pi f C / R, 0, 2 pi f)),
// which after one period is the rotation by 2 pi sqrt(C^2 + R^2) / R (= dtheta_r modulo 2 pi) about
// (C, 0, R) / sqrt(C^2 + R^2). The independent check of the integrator and of the spin plan.
Eigen::Quaterniond circleRollingOrientation(double R, double CMm, double fHz, double tS);

}  // namespace ballcloth::model
