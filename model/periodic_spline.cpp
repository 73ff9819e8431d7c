#include "model/periodic_spline.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ballcloth::model {
namespace {

// Solves the tridiagonal system with sub- and super-diagonal 1 and diagonal d (d[0] and d[n-1]
// may differ from the rest), right-hand side r, in place.
void thomas(std::vector<double> d, std::vector<Eigen::Vector2d>& r) {
  const std::size_t n = r.size();
  for (std::size_t i = 1; i < n; ++i) {
    const double w = 1.0 / d[i - 1];
    d[i] -= w;
    r[i] -= w * r[i - 1];
  }
  r[n - 1] /= d[n - 1];
  for (std::size_t i = n - 1; i-- > 0;) r[i] = (r[i] - r[i + 1]) / d[i];
}

}  // namespace

PeriodicSpline::PeriodicSpline(std::vector<Eigen::Vector2d> samples, double periodS)
    : y_(std::move(samples)), periodS_(periodS) {
  if (y_.size() < 3) {
    throw std::invalid_argument("a periodic spline needs at least 3 samples, got " +
                                std::to_string(y_.size()));
  }
  if (!std::isfinite(periodS) || periodS <= 0.0) {
    throw std::invalid_argument("the spline's period must be positive and finite, got " +
                                std::to_string(periodS) + " s");
  }
  for (const Eigen::Vector2d& y : y_) {
    if (!y.allFinite()) throw std::invalid_argument("a spline sample is not finite");
  }
  const std::size_t n = y_.size();
  h_ = periodS_ / static_cast<double>(n);
  std::vector<Eigen::Vector2d> rhs(n);
  for (std::size_t i = 0; i < n; ++i) {
    rhs[i] = 6.0 / (h_ * h_) * (y_[(i + 1) % n] - 2.0 * y_[i] + y_[(i + n - 1) % n]);
  }
  // Cyclic system A = T + v w^T with the corners A(0, n-1) = A(n-1, 0) = 1 folded into
  // T's first and last diagonal (gamma = -4): v = (gamma, 0, .., 1), w = (1, 0, .., 1 / gamma).
  const double gamma = -4.0;
  std::vector<double> d(n, 4.0);
  d[0] -= gamma;
  d[n - 1] -= 1.0 / gamma;
  std::vector<Eigen::Vector2d> z(n, Eigen::Vector2d::Zero());
  z[0].setConstant(gamma);
  z[n - 1].setConstant(1.0);
  thomas(d, rhs);
  thomas(d, z);  // both columns of z solve the same system; only one is needed
  const double z0 = z[0].x();
  const double zn = z[n - 1].x();
  const Eigen::Vector2d fact = (rhs[0] + rhs[n - 1] / gamma) / (1.0 + z0 + zn / gamma);
  m_.resize(n);
  for (std::size_t i = 0; i < n; ++i) m_[i] = rhs[i] - fact * z[i].x();
}

void PeriodicSpline::locate(double tS, int& i, double& s) const {
  double t = std::fmod(tS, periodS_);
  if (t < 0.0) t += periodS_;
  i = static_cast<int>(t / h_);
  if (i >= size()) i = size() - 1;  // t just below the period rounds up
  s = t - i * h_;
}

Eigen::Vector2d PeriodicSpline::derivativeAt(double tS) const {
  int i = 0;
  double s = 0.0;
  locate(tS, i, s);
  const double r = h_ - s;
  const int j = (i + 1) % size();
  return -m_[i] * (r * r / (2.0 * h_)) + m_[j] * (s * s / (2.0 * h_)) + (y_[j] - y_[i]) / h_ -
         (m_[j] - m_[i]) * (h_ / 6.0);
}

Eigen::Vector2d PeriodicSpline::at(double tS) const {
  int i = 0;
  double s = 0.0;
  locate(tS, i, s);
  const double r = h_ - s;
  const int j = (i + 1) % size();
  return m_[i] * (r * r * r / (6.0 * h_)) + m_[j] * (s * s * s / (6.0 * h_)) +
         (y_[i] / h_ - m_[i] * (h_ / 6.0)) * r + (y_[j] / h_ - m_[j] * (h_ / 6.0)) * s;
}

}  // namespace ballcloth::model
