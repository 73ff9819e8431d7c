// What a run knows of one IMU sample from the bench alone: the sample, the reference, the run's
// estimate of the ball and the command of its feedback loop. It is all a controller or an
// estimator may read; a simulated plant's truth is not part of it (SessionRow adds that for the
// recorder and the views, plant_truth.h).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

#include "device/hand/sample.h"

namespace ballcloth::device {

struct BenchRow {
  Sample sample;                // tS is the run's time (0 at the start of the plan)
  Eigen::Vector2d XcrMm{0, 0};  // reference contact point
  Eigen::Vector2d XceMm{0, 0};  // dead-reckoned contact point from the gyro
  // The run's Q (body -> base) after this sample; set by RunEvaluator::add(), empty elsewhere.
  std::optional<Eigen::Quaterniond> orientation;
  // The contact path the run's feedback loop commanded at this row's time (the reference plus its
  // correction, FeedbackLoop::commandAt()); set by RunController when the run has a loop, and
  // read back from the Xcc_mm, Ycc_mm columns, so a replay's rows carry it too.
  std::optional<Eigen::Vector2d> commandMm;
};

}  // namespace ballcloth::device
