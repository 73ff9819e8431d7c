// A simulated ball with the IMU inside it: a plant (ball_plant.h: the quasi-static model or the
// physics bench) and the sensor that reports its motion as the WitMotion in the ball does.
//
// The IMU reports, for the plant's ball: the body-frame gyro in deg/s as an ideal integrating gyro
// does, the constant body rate that turns the ball from its orientation at the previous reading to
// the current one (log(Q_prev^-1 Q) / dt), plus a constant bias and white Gaussian noise; the
// accelerometer reads the specific force the plant gives (for a ball at quasi-static rest "up",
// Q^-1 (0, 0, 1) g), plus noise, in the body frame; the device angles are roll, pitch, yaw (Z-Y-X
// Euler of Q, deg). A latency delays all three by latencyS (whole steps). Deterministic for a
// given seed and step sequence.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <deque>
#include <memory>
#include <random>
#include <string>

#include "device/simulation/ball_plant.h"
#include "device/simulation/imu_model.h"
#include "device/simulation/quasi_static_ball.h"
#include "model/params.h"

namespace ballcloth::device {

struct ImuReading {
  double tS = 0.0;                     // time the reading describes (before latency)
  Eigen::Vector3d gyroDps{0, 0, 0};    // body frame
  Eigen::Vector3d accG{0, 0, 0};       // body frame
  Eigen::Vector3d anglesDeg{0, 0, 0};  // roll, pitch, yaw
};

class BallSimulator {
 public:
  // The quasi-static plant with the IMU model's spin and roll efficiencies. Throws
  // std::invalid_argument for invalid params or IMU model, and NoStartEquilibrium when no
  // equilibrium exists at the start heights.
  BallSimulator(const model::Params& p, const ImuModel& imu = {},
                const Eigen::Vector2d& zStartMm = Eigen::Vector2d::Zero());
  // Any plant; the IMU model's efficiencies are then not used (the plant has its own losses).
  // Throws std::invalid_argument for a null plant or an invalid IMU model.
  BallSimulator(std::unique_ptr<BallPlant> plant, const ImuModel& imu);

  // Moves the fingertips to zMm over dtS (> 0) and advances the ball. Returns false (lastError()
  // says why) when the plant could not follow.
  bool step(double dtS, const Eigen::Vector2d& zMm);

  // What the IMU outputs now (latency applied; draws noise, so not const).
  ImuReading readImu();

  double timeS() const { return plant_->timeS(); }
  Eigen::Vector2d fingertipsMm() const { return plant_->fingertipsMm(); }
  // The plant's truth now (not delayed): for the recorder and the views.
  PlantTruth truth() const { return plant_->truth(); }
  Eigen::Vector2d contactMm() const { return plant_->truth().XcMm; }
  // Body -> base.
  Eigen::Quaterniond orientation() const { return plant_->orientation(); }
  // The ball's base-frame angular velocity over the last step, rad/s.
  Eigen::Vector3d omegaBase() const { return plant_->omegaBase(); }
  const std::string& lastError() const { return plant_->lastError(); }
  const model::Params& params() const { return plant_->params(); }
  const BallPlant& plant() const { return *plant_; }

 private:
  struct Pose {
    double tS;
    Eigen::Quaterniond Q;
    Eigen::Vector3d specificForceBaseG;
  };

  void remember();

  std::unique_ptr<BallPlant> plant_;
  ImuModel imu_;
  std::deque<Pose> history_;  // poses of the last latencyS (+ one), for the delayed IMU
  Pose lastRead_{0.0, Eigen::Quaterniond::Identity(), Eigen::Vector3d::UnitZ()};
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace ballcloth::device
