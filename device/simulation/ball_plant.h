// A simulated plant of the ball on the cloth, driven by the fingertip heights: the quasi-static
// model (QuasiStaticBall, quasi_static_ball.h) or a physics bench. BallSimulator (ball_simulator.h) puts the IMU in whichever it is given, and
// the simulated hand and ballcloth-sim step it, so every simulated bench shares one sensor model
// and one path for the plant's truth.
//
// Frames and units are the model's (docs/model.md section 1): mm, the base frame Σ with the
// fingertip triangle's centroid at the origin and z up, the contact point in the flat-cloth frame.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "device/hand/plant_truth.h"
#include "model/params.h"

namespace ballcloth::device {

class BallPlant {
 public:
  virtual ~BallPlant() = default;

  // Moves fingertips 1 and 2 to fingertipsMm over dtS (> 0) and advances the ball. Returns false
  // when the plant could not follow (no equilibrium there, a physics step that failed); then
  // lastError() says why, in English, and the ball's state stays finite.
  virtual bool step(double dtS, const Eigen::Vector2d& fingertipsMm) = 0;

  virtual double timeS() const = 0;
  // The fingertip heights the ball lies on now, mm.
  virtual Eigen::Vector2d fingertipsMm() const = 0;
  // The ball and its contact now; the cloth mesh where the plant simulates one.
  virtual PlantTruth truth() const = 0;
  // The ball's orientation, body -> base.
  virtual Eigen::Quaterniond orientation() const = 0;
  // The ball's angular velocity in the base frame, rad/s (over the last step).
  virtual Eigen::Vector3d omegaBase() const = 0;
  // What an accelerometer at the ball's centre reads, in the base frame, g: (0, 0, 1) for a ball
  // at rest or moving quasi-statically.
  virtual Eigen::Vector3d specificForceBaseG() const { return Eigen::Vector3d::UnitZ(); }
  virtual const std::string& lastError() const = 0;
  // The geometry the plant simulates (the bench's own a, A, R).
  virtual const model::Params& params() const = 0;
};

}  // namespace ballcloth::device
