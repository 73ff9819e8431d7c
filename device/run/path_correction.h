// A correction of the commanded contact path over one period of the reference: `bins` values
// (x, y) in mm at the phases (j + 0.5) / bins, read between them by periodic linear interpolation
// (docs/model.md section 12.3).
#pragma once

#include <Eigen/Core>

namespace ballcloth::device {

using PathCorrection = Eigen::Matrix<double, Eigen::Dynamic, 2>;

// The correction at phase in [0, 1) of the period.
Eigen::Vector2d correctionAt(const PathCorrection& c, double phase);

// Circular Gaussian smoothing over the period with sigma in bins: symmetric, so zero-phase.
PathCorrection smoothPeriodic(const PathCorrection& c, double sigmaBins);

}  // namespace ballcloth::device
