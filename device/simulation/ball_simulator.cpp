#include "device/simulation/ball_simulator.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "device/simulation/imu_resolution.h"
#include "model/orientation.h"

namespace ballcloth::device {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

model::OrientationEstimatorGains fusionGains() {
  model::OrientationEstimatorGains g;
  g.kP = BallSimulator::kFusionGainPerS;
  return g;
}

const ImuModel& checked(const ImuModel& imu) {
  if (auto error = validate(imu)) throw std::invalid_argument(*error);
  return imu;
}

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
    : BallSimulator(std::make_unique<QuasiStaticBall>(p, checked(imu).rollEfficiency,
                                                      imu.rollingEfficiency, zStartMm),
                    imu) {}

BallSimulator::BallSimulator(std::unique_ptr<BallPlant> plant, const ImuModel& imu)
    : plant_(std::move(plant)), imu_(checked(imu)), rng_(imu.seed), fusion_(fusionGains()) {
  if (!plant_) throw std::invalid_argument("simulated ball: no plant");
  lastRead_ = {plant_->timeS(), plant_->orientation(), plant_->specificForceBaseG()};
  restartFusion();
  remember();
}

void BallSimulator::restartFusion() {
  fusion_.reset(lastRead_.Q * mount_);
  fusionAcc_ = mount_.conjugate() * (lastRead_.Q.conjugate() * lastRead_.specificForceBaseG);
}

void BallSimulator::setSensorMounting(const Eigen::Quaterniond& sensorToBall) {
  mount_ = sensorToBall.normalized();
  restartFusion();
}

void BallSimulator::remember() {
  const double tS = plant_->timeS();
  history_.push_back({tS, plant_->orientation(), plant_->specificForceBaseG()});
  // Keep one pose older than the latency window: the IMU reads the pose at tS - latency.
  while (history_.size() > 2 && history_[1].tS <= tS - imu_.latencyS) history_.pop_front();
}

bool BallSimulator::step(double dtS, const Eigen::Vector2d& zMm) {
  const bool moved = plant_->step(dtS, zMm);
  remember();
  return moved;
}

ImuReading BallSimulator::readImu() {
  const double tRead = plant_->timeS() - imu_.latencyS;
  // The newest pose at or before tRead (the oldest kept when the run is younger than the latency).
  const Pose* pose = &history_.front();
  for (const Pose& p : history_) {
    if (p.tS <= tRead + 1e-12) pose = &p;
  }
  ImuReading r;
  r.tS = pose->tS;
  const double dt = pose->tS - lastRead_.tS;
  Eigen::Vector3d gyroBall = imu_.gyroBiasDps;
  if (dt > 0.0) {
    const Eigen::Vector3d bodyRotation =
        model::rotationVectorFromQuaternion(lastRead_.Q.conjugate() * pose->Q);
    gyroBall += bodyRotation / dt * kDegPerRad;
  }
  lastRead_ = *pose;
  const Eigen::Quaterniond toSensor = mount_.conjugate();
  Eigen::Vector3d gyro = toSensor * gyroBall;
  Eigen::Vector3d acc = toSensor * (pose->Q.conjugate() * pose->specificForceBaseG);
  if (imu_.gyroNoiseDps > 0.0) {
    for (int i = 0; i < 3; ++i) gyro[i] += imu_.gyroNoiseDps * normal_(rng_);
  }
  if (imu_.accNoiseG > 0.0) {
    for (int i = 0; i < 3; ++i) acc[i] += imu_.accNoiseG * normal_(rng_);
  }
  // The on-board fusion sees its own readings, at the sensor's precision, not the frame's. Each
  // step turns by the gyro over the interval and corrects the tilt the estimate had at its start
  // against the accelerometer read there, so exact readings leave it exact.
  if (dt > 0.0) fusion_.update(gyro * kRadPerDeg, fusionAcc_, dt);
  fusionAcc_ = acc;
  r.gyroDps = asImuCarries(gyro, kSimulatedGyroFullScaleDps);
  r.accG = asImuCarries(acc, kSimulatedAccFullScaleG);
  r.anglesDeg = asImuCarries(model::rollPitchYawFromQuaternion(fusion_.orientation()) * kDegPerRad,
                             kSimulatedAngleFullScaleDeg);
  return r;
}

}  // namespace ballcloth::device
