#include "device/run/path_correction.h"

#include <cmath>
#include <vector>

namespace ballcloth::device {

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
  const long half = std::min<long>(n / 2, static_cast<long>(std::ceil(4.0 * sigmaBins)));
  std::vector<double> w;
  double sum = 0.0;
  for (long k = -half; k <= half; ++k) {
    w.push_back(std::exp(-0.5 * (k / sigmaBins) * (k / sigmaBins)));
    sum += w.back();
  }
  PathCorrection out = PathCorrection::Zero(n, 2);
  for (long i = 0; i < n; ++i) {
    for (long k = -half; k <= half; ++k) {
      out.row(i) += w[static_cast<std::size_t>(k + half)] / sum * c.row(((i + k) % n + n) % n);
    }
  }
  return out;
}

}  // namespace ballcloth::device
