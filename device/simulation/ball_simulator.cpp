#include "device/simulation/ball_simulator.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "model/orientation.h"

namespace ballcloth::device {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// Twist of Q about the base vertical in the swing-twist decomposition Q = Rz(psi) S, psi in
// (-pi, pi]; the swing S turns about a horizontal axis only.
double twistAboutVertical(const Eigen::Quaterniond& Q) { return 2.0 * std::atan2(Q.z(), Q.w()); }

double wrapPi(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

// Continues an unwrapped angle to the wrapped value measured now (steps are far below pi).
double unwrapTo(double previous, double wrapped) { return previous + wrapPi(wrapped - previous); }

}  // namespace

std::optional<std::string> validate(const ImuModel& m) {
  if (!std::isfinite(m.rollingEfficiency) || m.rollingEfficiency <= 0.0 ||
      m.rollingEfficiency > 1.0) {
    return "IMU model: spin efficiency (rolling efficiency) must be in (0, 1], got " +
           std::to_string(m.rollingEfficiency);
  }
  if (!std::isfinite(m.rollEfficiency) || m.rollEfficiency <= 0.0 || m.rollEfficiency > 1.0) {
    return "IMU model: roll efficiency must be in (0, 1], got " + std::to_string(m.rollEfficiency);
  }
  if (!std::isfinite(m.gyroNoiseDps) || m.gyroNoiseDps < 0.0) {
    return "IMU model: gyro noise must be >= 0 deg/s, got " + std::to_string(m.gyroNoiseDps);
  }
  if (!m.gyroBiasDps.allFinite()) return "IMU model: gyro bias must be finite";
  if (!std::isfinite(m.accNoiseG) || m.accNoiseG < 0.0) {
    return "IMU model: accelerometer noise must be >= 0 g, got " + std::to_string(m.accNoiseG);
  }
  if (!std::isfinite(m.latencyS) || m.latencyS < 0.0 || m.latencyS > 1.0) {
    return "IMU model: latency must be in [0, 1] s, got " + std::to_string(m.latencyS);
  }
  return std::nullopt;
}

BallSimulator::BallSimulator(const model::Params& p, const ImuModel& imu,
                             const Eigen::Vector2d& zStartMm)
    : solver_(p), imu_(imu), zMm_(zStartMm), modelBall_(p.R), rng_(imu.seed) {
  if (auto error = model::validate(p)) throw std::invalid_argument(*error);
  if (auto error = validate(imu)) throw std::invalid_argument(*error);
  eq_ = solver_.solve(zStartMm);
  if (!eq_.ok()) {
    throw NoStartEquilibrium("simulated ball: no equilibrium at the start heights: " + eq_.reason,
                             eq_.why);
  }
  modelBall_ = model::RollingBall(p.R, eq_.Xc);
  history_.push_back({0.0, Q_});
}

bool BallSimulator::step(double dtS, const Eigen::Vector2d& zMm) {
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
  const double rho = imu_.rollEfficiency;
  const Eigen::Vector3d realRolling = rho == 1.0 ? rollingBase : Eigen::Vector3d(rho * rollingBase);
  double impliedTwist = modelTwistRad_;
  if (rho != 1.0) {
    slipFreeQ_ = (model::quaternionFromRotationVector(realRolling) * slipFreeQ_).normalized();
    slipFreeTwistRad_ = unwrapTo(slipFreeTwistRad_, twistAboutVertical(slipFreeQ_));
    impliedTwist = slipFreeTwistRad_;
  }

  // The real ball rolls by that, then gives back (1 - eta) of the spin it built up about the
  // vertical.
  const Eigen::Quaterniond rolled =
      (model::quaternionFromRotationVector(realRolling) * Q_).normalized();
  const double rolledTwist = unwrapTo(twistRad_, twistAboutVertical(rolled));
  const double slip = imu_.rollingEfficiency * impliedTwist - rolledTwist;
  Q_ =
      (Eigen::Quaterniond(Eigen::AngleAxisd(slip, Eigen::Vector3d::UnitZ())) * rolled).normalized();
  twistRad_ = rolledTwist + slip;
  omegaBase_ = (realRolling + slip * Eigen::Vector3d::UnitZ()) / dtS;

  history_.push_back({tS_, Q_});
  // Keep one pose older than the latency window: the IMU reads the pose at tS - latency.
  while (history_.size() > 2 && history_[1].tS <= tS_ - imu_.latencyS) history_.pop_front();
  return moved;
}

ImuReading BallSimulator::readImu() {
  const double tRead = tS_ - imu_.latencyS;
  // The newest pose at or before tRead (the oldest kept when the run is younger than the latency).
  const Pose* pose = &history_.front();
  for (const Pose& p : history_) {
    if (p.tS <= tRead + 1e-12) pose = &p;
  }
  ImuReading r;
  r.tS = pose->tS;
  const double dt = pose->tS - lastRead_.tS;
  if (dt > 0.0) {
    const Eigen::Vector3d bodyRotation =
        model::rotationVectorFromQuaternion(lastRead_.Q.conjugate() * pose->Q);
    r.gyroDps = bodyRotation / dt * kDegPerRad;
  }
  lastRead_ = *pose;
  r.accG = pose->Q.conjugate() * Eigen::Vector3d::UnitZ();
  r.anglesDeg = model::rollPitchYawFromQuaternion(pose->Q) * kDegPerRad;

  r.gyroDps += imu_.gyroBiasDps;
  if (imu_.gyroNoiseDps > 0.0) {
    for (int i = 0; i < 3; ++i) r.gyroDps[i] += imu_.gyroNoiseDps * normal_(rng_);
  }
  if (imu_.accNoiseG > 0.0) {
    for (int i = 0; i < 3; ++i) r.accG[i] += imu_.accNoiseG * normal_(rng_);
  }
  return r;
}

}  // namespace ballcloth::device
