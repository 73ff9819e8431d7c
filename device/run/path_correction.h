// A correction of the commanded contact path over one period of the reference: `bins` values
// (x, y) in mm at the phases (j + 0.5) / bins, read between them by periodic linear interpolation
// (docs/model.md section 12.3), and the two periodic filters of the orbit learning law: the
// circular Gaussian low-pass (its Q filter) and the time shift (its learning filter's lead).
#pragma once

#include <Eigen/Core>

namespace ballcloth::device {

using PathCorrection = Eigen::Matrix<double, Eigen::Dynamic, 2>;

// The correction at phase in [0, 1) of the period.
Eigen::Vector2d correctionAt(const PathCorrection& c, double phase);

// Circular Gaussian smoothing over the period with sigma in bins: symmetric, so zero-phase.
PathCorrection smoothPeriodic(const PathCorrection& c, double sigmaBins);

// What smoothPeriodic(., sigmaBins) does to harmonic m (m cycles per period) of a path of n bins:
// its kernel's discrete Fourier transform, real because the kernel is symmetric; 1 at m = 0.
double smoothingResponse(long n, double sigmaBins, long m);

// The path read `fraction` of the period later: out(phase) = c(phase + fraction), by its discrete
// Fourier series, so every harmonic below n / 2 keeps its amplitude and turns by 2 pi m fraction.
// An even n's harmonic n / 2 has no phase the bins can show and keeps its cosine part.
PathCorrection shiftPeriodic(const PathCorrection& c, double fraction);

}  // namespace ballcloth::device
