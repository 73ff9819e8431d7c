// The ball on the quasi-static model (docs/model.md sections 3 and 5): the plant of the "ideal"
// and the calibrated "paper" benches.
//
// At every step the contact point is the static equilibrium Xc0(z) at the current fingertip heights
// (EquilibriumSolver, warm-started from the previous step). The ball rolls between steps by the
// rolling constraint along the straight segment dXc (model::RollingBall): the "model ball".
//
// A real cloth lets the ball turn less than the constraint says (docs/model.md, "The simulated
// bench"). The contact point still follows Xc0 of the given (the bench's own) geometry, but:
//   roll efficiency rho (micro-slip): each step the simulated ("real") ball turns by rho times the
//     model's rolling vector, so its horizontal rotation, and the contact path dead-reckoned from
//     its gyro, is rho times what the contact point's motion implies;
//   spin efficiency eta: it then turns about e_z by whatever keeps its twist about the vertical
//     (swing-twist decomposition, unwrapped) at eta times the twist of a ball rolled by the same
//     reduced vectors without losing spin (the rolling constraint applied to its real rolling;
//     with rho = 1 that is the model ball). Its spin about the vertical is eta times what its real
//     rolling implies (to first order in the axis tilt).
// rho = eta = 1 is the model. These losses are chosen, not simulated: a physics bench is the plant
// in which they emerge.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <stdexcept>
#include <string>

#include "device/simulation/ball_plant.h"
#include "model/equilibrium.h"
#include "model/equilibrium_solver.h"
#include "model/params.h"
#include "model/rolling.h"

namespace ballcloth::device {

// Thrown when the cloth cannot hold the ball at the start heights; why says so as data, for front
// ends that word it themselves.
struct NoStartEquilibrium : std::invalid_argument {
  NoStartEquilibrium(const std::string& what, model::NoEquilibriumReason reason)
      : std::invalid_argument(what), why(std::move(reason)) {}
  model::NoEquilibriumReason why;
};

class QuasiStaticBall : public BallPlant {
 public:
  // Throws std::invalid_argument for invalid params or an efficiency outside (0, 1], and
  // NoStartEquilibrium when no equilibrium exists at the start heights.
  explicit QuasiStaticBall(const model::Params& p, double rollEfficiency = 1.0,
                           double spinEfficiency = 1.0,
                           const Eigen::Vector2d& zStartMm = Eigen::Vector2d::Zero());

  bool step(double dtS, const Eigen::Vector2d& fingertipsMm) override;
  double timeS() const override { return tS_; }
  Eigen::Vector2d fingertipsMm() const override { return zMm_; }
  PlantTruth truth() const override;
  Eigen::Quaterniond orientation() const override { return Q_; }
  Eigen::Vector3d omegaBase() const override { return omegaBase_; }
  const std::string& lastError() const override { return lastError_; }
  const model::Params& params() const override { return solver_.params(); }

  const model::Equilibrium& equilibrium() const { return eq_; }
  const Eigen::Vector2d& contactMm() const { return eq_.Xc; }  // the model's Xc0(z)
  // The ideal model ball, which rolls without either loss.
  const Eigen::Quaterniond& modelOrientation() const { return modelBall_.orientation(); }

 private:
  model::EquilibriumSolver solver_;
  double rho_;
  double eta_;
  double tS_ = 0.0;
  Eigen::Vector2d zMm_;
  model::Equilibrium eq_;
  model::RollingBall modelBall_;
  double modelTwistRad_ = 0.0;  // unwrapped twist of the model ball about e_z
  double twistRad_ = 0.0;       // the same for the real ball
  // The ball that rolls the real (reduced) rolling without losing spin, used when rho < 1.
  Eigen::Quaterniond slipFreeQ_ = Eigen::Quaterniond::Identity();
  double slipFreeTwistRad_ = 0.0;
  Eigen::Quaterniond Q_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d omegaBase_ = Eigen::Vector3d::Zero();
  std::string lastError_;
};

}  // namespace ballcloth::device
