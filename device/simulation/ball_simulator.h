// The ball of the simulated bench on the quasi-static model (docs/model.md sections 3 and 5), and
// the IMU inside it.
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
// rho = eta = 1 is the model.
//
// The IMU reports, for the real ball: the body-frame gyro in deg/s as an ideal integrating gyro
// does, the constant body rate that turns the ball from its orientation at the previous reading to
// the current one (log(Q_prev^-1 Q) / dt), plus a constant bias and white Gaussian noise; the
// accelerometer reads the specific force of a ball at quasi-static rest, "up" in the body frame,
// Q^-1 (0, 0, 1) g (plus noise); the device angles are roll, pitch, yaw (Z-Y-X Euler of Q, deg). A
// latency delays all three by latencyS (whole steps). Deterministic for a given seed and step
// sequence.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <deque>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>

#include "device/simulation/imu_model.h"
#include "model/equilibrium.h"
#include "model/equilibrium_solver.h"
#include "model/params.h"
#include "model/rolling.h"

namespace ballcloth::device {

struct ImuReading {
  double tS = 0.0;                     // time the reading describes (before latency)
  Eigen::Vector3d gyroDps{0, 0, 0};    // body frame
  Eigen::Vector3d accG{0, 0, 0};       // body frame
  Eigen::Vector3d anglesDeg{0, 0, 0};  // roll, pitch, yaw
};

// Thrown by BallSimulator when the cloth cannot hold the ball at the start heights; why says so as
// data, for front ends that word it themselves.
struct NoStartEquilibrium : std::invalid_argument {
  NoStartEquilibrium(const std::string& what, model::NoEquilibriumReason reason)
      : std::invalid_argument(what), why(std::move(reason)) {}
  model::NoEquilibriumReason why;
};

class BallSimulator {
 public:
  // Throws std::invalid_argument for invalid params or IMU model, and NoStartEquilibrium when no
  // equilibrium exists at the start heights.
  BallSimulator(const model::Params& p, const ImuModel& imu = {},
                const Eigen::Vector2d& zStartMm = Eigen::Vector2d::Zero());

  // Moves the fingertips to zMm over dtS (> 0) and advances the ball. Returns false (the ball stays
  // where it was, lastError() says why) when the model has no equilibrium at zMm.
  bool step(double dtS, const Eigen::Vector2d& zMm);

  // What the IMU outputs now (latency applied; draws noise, so not const).
  ImuReading readImu();

  double timeS() const { return tS_; }
  const Eigen::Vector2d& fingertipsMm() const { return zMm_; }
  const model::Equilibrium& equilibrium() const { return eq_; }
  const Eigen::Vector2d& contactMm() const { return eq_.Xc; }  // the model's Xc0(z)
  // Body -> base of the simulated (real) ball and of the ideal model ball.
  const Eigen::Quaterniond& orientation() const { return Q_; }
  const Eigen::Quaterniond& modelOrientation() const { return modelBall_.orientation(); }
  // The real ball's base-frame angular velocity over the last step, rad/s.
  const Eigen::Vector3d& omegaBase() const { return omegaBase_; }
  const std::string& lastError() const { return lastError_; }
  const model::Params& params() const { return solver_.params(); }

 private:
  struct Pose {
    double tS;
    Eigen::Quaterniond Q;
  };

  model::EquilibriumSolver solver_;
  ImuModel imu_;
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
  std::deque<Pose> history_;  // poses of the last latencyS (+ one), for the delayed IMU
  Pose lastRead_{0.0, Eigen::Quaterniond::Identity()};
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::string lastError_;
};

}  // namespace ballcloth::device
