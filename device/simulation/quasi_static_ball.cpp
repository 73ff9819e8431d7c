#include "device/simulation/quasi_static_ball.h"

#include <cmath>
#include <numbers>
#include <utility>

#include "model/number_text.h"
#include "model/orientation.h"

namespace ballcloth::device {

namespace {

// Twist of Q about the base vertical in the swing-twist decomposition Q = Rz(psi) S, psi in
// (-pi, pi]; the swing S turns about a horizontal axis only.
double twistAboutVertical(const Eigen::Quaterniond& Q) { return 2.0 * std::atan2(Q.z(), Q.w()); }

double wrapPi(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

// Continues an unwrapped angle to the wrapped value measured now (steps are far below pi).
double unwrapTo(double previous, double wrapped) { return previous + wrapPi(wrapped - previous); }

bool inUnit(double v) { return std::isfinite(v) && v > 0.0 && v <= 1.0; }

const model::Params& checked(const model::Params& p, double rho, double eta) {
  if (auto error = model::validate(p)) throw std::invalid_argument(*error);
  if (!inUnit(eta)) {
    throw std::invalid_argument(
        "IMU model: spin efficiency (rolling efficiency) must be in (0, 1], got " +
        model::numberText(eta));
  }
  if (!inUnit(rho)) {
    throw std::invalid_argument("IMU model: roll efficiency must be in (0, 1], got " +
                                model::numberText(rho));
  }
  return p;
}

}  // namespace

QuasiStaticBall::QuasiStaticBall(const model::Params& p, double rollEfficiency,
                                 double spinEfficiency, const Eigen::Vector2d& zStartMm)
    : solver_(checked(p, rollEfficiency, spinEfficiency)),
      rho_(rollEfficiency),
      eta_(spinEfficiency),
      zMm_(zStartMm),
      modelBall_(p.R) {
  eq_ = solver_.solve(zStartMm);
  if (!eq_.ok()) {
    throw NoStartEquilibrium("simulated ball: no equilibrium at the start heights: " + eq_.reason,
                             eq_.why);
  }
  modelBall_ = model::RollingBall(p.R, eq_.Xc);
}

PlantTruth QuasiStaticBall::truth() const {
  PlantTruth t;
  t.XcMm = eq_.Xc;
  t.xGMm = eq_.xG;
  t.Q = Q_;
  return t;
}

bool QuasiStaticBall::step(double dtS, const Eigen::Vector2d& zMm) {
  if (!(dtS > 0.0) || !std::isfinite(dtS) || !zMm.allFinite()) {
    lastError_ = "simulated ball: step needs dt > 0 and finite heights";
    return false;
  }
  model::Equilibrium next = solver_.solve(zMm, eq_);
  tS_ += dtS;
  bool moved = next.ok();
  Eigen::Vector3d rollingBase = Eigen::Vector3d::Zero();
  if (moved) {
    zMm_ = zMm;
    rollingBase = modelBall_.rollTo(next.Xc);
    eq_ = std::move(next);
    lastError_.clear();
  } else {
    lastError_ = "simulated ball: no equilibrium at z = (" + std::to_string(zMm.x()) + ", " +
                 std::to_string(zMm.y()) + ") mm: " + next.reason;
  }
  modelTwistRad_ = unwrapTo(modelTwistRad_, twistAboutVertical(modelBall_.orientation()));

  // Micro-slip: the real ball turns about the horizontal by only rho of the model's rolling. The
  // spin its reduced rolling implies is that of a ball rolled by the same reduced vector without
  // losing spin (on the ideal bench, rho = 1, the model ball itself).
  const Eigen::Vector3d realRolling =
      rho_ == 1.0 ? rollingBase : Eigen::Vector3d(rho_ * rollingBase);
  double impliedTwist = modelTwistRad_;
  if (rho_ != 1.0) {
    slipFreeQ_ = (model::quaternionFromRotationVector(realRolling) * slipFreeQ_).normalized();
    slipFreeTwistRad_ = unwrapTo(slipFreeTwistRad_, twistAboutVertical(slipFreeQ_));
    impliedTwist = slipFreeTwistRad_;
  }

  // The real ball rolls by that, then gives back (1 - eta) of the spin it built up about the
  // vertical.
  const Eigen::Quaterniond rolled =
      (model::quaternionFromRotationVector(realRolling) * Q_).normalized();
  const double rolledTwist = unwrapTo(twistRad_, twistAboutVertical(rolled));
  const double slip = eta_ * impliedTwist - rolledTwist;
  Q_ =
      (Eigen::Quaterniond(Eigen::AngleAxisd(slip, Eigen::Vector3d::UnitZ())) * rolled).normalized();
  twistRad_ = rolledTwist + slip;
  omegaBase_ = (realRolling + slip * Eigen::Vector3d::UnitZ()) / dtS;
  return moved;
}

}  // namespace ballcloth::device
