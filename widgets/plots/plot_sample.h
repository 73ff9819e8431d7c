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
  // The three estimates of the contact point (docs/model.md section 5.7): the gyro's dead
  // reckoning, the kinematic contact (the equilibrium at the measured heights) and the fused one.
  Eigen::Vector2d XceMm{kNaN, kNaN};
  Eigen::Vector2d XckMm{kNaN, kNaN};
  Eigen::Vector2d XcfMm{kNaN, kNaN};
  Eigen::Vector2d XccMm{kNaN, kNaN};  // the contact path a feedback loop commanded, when one runs
  // The slip indicator over the last window (one period): the gyro's path over the kinematic one.
  double slipIndicator = kNaN;
  double spinDegPerS = kNaN;  // measured spin rate about the vertical
  double spinTargetDegPerS = kNaN;
  Eigen::Vector3d eulerDeg{kNaN, kNaN, kNaN};  // ball roll, pitch, yaw
};

}  // namespace ballcloth::widgets
