#include "device/run/path_correction.h"

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

namespace ballcloth::device {

namespace {

// The normalised circular Gaussian kernel w[k + half], k in [-half, half].
std::vector<double> gaussianKernel(long n, double sigmaBins, long& half) {
  half = std::min<long>(n / 2, static_cast<long>(std::ceil(4.0 * sigmaBins)));
  std::vector<double> w;
  double sum = 0.0;
  for (long k = -half; k <= half; ++k) {
    w.push_back(std::exp(-0.5 * (k / sigmaBins) * (k / sigmaBins)));
    sum += w.back();
  }
  for (double& v : w) v /= sum;
  return w;
}

}  // namespace

Eigen::Vector2d correctionAt(const PathCorrection& c, double phase) {
  const long n = c.rows();
  if (n == 0) return Eigen::Vector2d::Zero();
  const double x = (phase - std::floor(phase)) * static_cast<double>(n) - 0.5;
  const double lower = std::floor(x);
  const double u = x - lower;
  const long i = ((static_cast<long>(lower) % n) + n) % n;
  const long j = (i + 1) % n;
  return ((1.0 - u) * c.row(i) + u * c.row(j)).transpose();
}

PathCorrection smoothPeriodic(const PathCorrection& c, double sigmaBins) {
  const long n = c.rows();
  if (n == 0 || !(sigmaBins > 0.0)) return c;
  long half = 0;
  const std::vector<double> w = gaussianKernel(n, sigmaBins, half);
  PathCorrection out = PathCorrection::Zero(n, 2);
  for (long i = 0; i < n; ++i) {
    for (long k = -half; k <= half; ++k) {
      out.row(i) += w[static_cast<std::size_t>(k + half)] * c.row(((i + k) % n + n) % n);
    }
  }
  return out;
}

double smoothingResponse(long n, double sigmaBins, long m) {
  if (n <= 0 || !(sigmaBins > 0.0)) return 1.0;
  long half = 0;
  const std::vector<double> w = gaussianKernel(n, sigmaBins, half);
  double r = 0.0;
  for (long k = -half; k <= half; ++k) {
    r += w[static_cast<std::size_t>(k + half)] *
         std::cos(2.0 * std::numbers::pi * static_cast<double>(m * k) / static_cast<double>(n));
  }
  return r;
}

PathCorrection shiftPeriodic(const PathCorrection& c, double fraction) {
  const long n = c.rows();
  if (n == 0 || fraction == 0.0) return c;
  using Complex = std::complex<double>;
  const double step = 2.0 * std::numbers::pi / static_cast<double>(n);
  std::vector<Complex> twiddle(static_cast<std::size_t>(n));  // e^{-i step j}
  for (long j = 0; j < n; ++j) twiddle[static_cast<std::size_t>(j)] = std::polar(1.0, -step * j);
  PathCorrection out = PathCorrection::Zero(n, 2);
  const double shiftBins = fraction * static_cast<double>(n);
  for (long m = 0; m <= n / 2; ++m) {
    // X_m = sum_j c_j e^{-i step m j} for both columns.
    Complex X[2] = {{0.0, 0.0}, {0.0, 0.0}};
    for (long j = 0; j < n; ++j) {
      const Complex t = twiddle[static_cast<std::size_t>((m * j) % n)];
      X[0] += c(j, 0) * t;
      X[1] += c(j, 1) * t;
    }
    // A real series: harmonics 0 and n / 2 (even n) once, the others with their mirror image.
    const bool single = m == 0 || 2 * m == n;
    const double weight = (single ? 1.0 : 2.0) / static_cast<double>(n);
    for (long j = 0; j < n; ++j) {
      const double angle = step * static_cast<double>(m) * (static_cast<double>(j) + shiftBins);
      const Complex e = std::polar(1.0, angle);
      for (int col = 0; col < 2; ++col) {
        out(j, col) +=
            2 * m == n ? weight * X[col].real() * std::cos(angle) : weight * (X[col] * e).real();
      }
    }
  }
  return out;
}

}  // namespace ballcloth::device
