// One row of live data for the plots: what the main window derives from a device::Sample and the
// model at one instant. NaN marks a value that is not known at that instant (no IMU yet, no spin
// target in orbit mode); the plots leave a gap there.
#pragma once

#include <Eigen/Core>
#include <limits>

namespace ballcloth::widgets {

struct PlotSample {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  double tS = 0.0;
  Eigen::Vector2d XcrMm{kNaN, kNaN};  // reference contact point, cloth coordinates
  Eigen::Vector2d XceMm{kNaN, kNaN};  // measured (estimated from the gyro) contact point
  Eigen::Vector2d XccMm{kNaN, kNaN};  // the contact path a feedback loop commanded, when one runs
  double spinDegPerS = kNaN;          // measured spin rate about the vertical
  double spinTargetDegPerS = kNaN;
  Eigen::Vector3d eulerDeg{kNaN, kNaN, kNaN};  // ball roll, pitch, yaw
};

}  // namespace ballcloth::widgets
