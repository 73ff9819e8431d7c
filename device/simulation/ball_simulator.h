// A simulated ball with the IMU inside it: a plant (ball_plant.h: the quasi-static model or the
// physics bench) and the sensor that reports its motion as the WitMotion in the ball does, and no
// better (docs/model.md section 10.1):
//
//   gyro          the constant body rate that turns the ball from its pose at the previous reading
//                 to the current one (log(Q_prev^-1 Q) / dt, what an ideal integrating gyro
//                 reports), plus a constant bias (ball frame) and white Gaussian noise;
//   accelerometer the specific force the plant gives (for a ball at quasi-static rest "up",
//                 Q^-1 (0, 0, 1) g), plus white Gaussian noise;
//   angles        roll, pitch, yaw (Z-Y-X, deg) of the sensor's own on-board fusion, not of the
//                 true pose: a complementary filter (model::OrientationEstimator with
//                 kP = kFusionGainPerS, no integral term) of the sensor's noisy, biased gyro and
//                 its noisy accelerometer, started at the true pose (a sensor that had settled
//                 before the stream). Gravity holds its roll and pitch near the truth; its yaw has
//                 nothing to hold it and drifts with the integrated bias and noise, as a 6-axis
//                 sensor's does;
//   resolution    each reported value rounded to the WitMotion frame's step (gyro 2000/32768 deg/s,
//                 acceleration 16/32768 g, angles 180/32768 deg; device/witmotion/frame.h) and
//                 saturated at its full scale, so the in-process hand reads what a frame carries.
//
// A mounting tilt (setSensorMounting) turns the sensor in the ball: every reading, the bias
// included, is then in the sensor's frame and the angles are the sensor's. A latency delays all
// three by latencyS (whole steps). Deterministic for a given seed and step sequence.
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
#include "model/orientation_estimator.h"
#include "model/params.h"

namespace ballcloth::device {

struct ImuReading {
  double tS = 0.0;                     // time the reading describes (before latency)
  Eigen::Vector3d gyroDps{0, 0, 0};    // sensor frame (the ball's unless mounted askew)
  Eigen::Vector3d accG{0, 0, 0};       // sensor frame
  Eigen::Vector3d anglesDeg{0, 0, 0};  // roll, pitch, yaw of the on-board fusion
};

class BallSimulator {
 public:
  // The on-board fusion's tilt correction, 1/s: tilt errors decay as exp(-kP t).
  static constexpr double kFusionGainPerS = 1.0;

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

  // What the IMU outputs now (latency applied; draws noise and runs the fusion, so not const).
  ImuReading readImu();
  // Turns the sensor in the ball (sensor -> ball) and restarts its fusion at the true pose.
  void setSensorMounting(const Eigen::Quaterniond& sensorToBall);
  // The fusion's orientation of the sensor (sensor -> base): what the angles report.
  const Eigen::Quaterniond& fusedOrientation() const { return fusion_.orientation(); }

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
  // The plant cannot go on (BallPlant::broken()): the run ends with lastError().
  bool broken() const { return plant_->broken(); }
  const model::Params& params() const { return plant_->params(); }
  const BallPlant& plant() const { return *plant_; }

 private:
  struct Pose {
    double tS;
    Eigen::Quaterniond Q;
    Eigen::Vector3d specificForceBaseG;
  };

  void remember();
  void restartFusion();  // at the pose of the last reading

  std::unique_ptr<BallPlant> plant_;
  ImuModel imu_;
  std::deque<Pose> history_;  // poses of the last latencyS (+ one), for the delayed IMU
  Pose lastRead_{0.0, Eigen::Quaterniond::Identity(), Eigen::Vector3d::UnitZ()};
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Eigen::Quaterniond mount_ = Eigen::Quaterniond::Identity();  // sensor -> ball
  model::OrientationEstimator fusion_;
  Eigen::Vector3d fusionAcc_ = Eigen::Vector3d::UnitZ();  // the accelerometer at the last reading
};

}  // namespace ballcloth::device
