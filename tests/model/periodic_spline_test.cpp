#include "model/periodic_spline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace ballcloth::model {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// A smooth closed curve with two harmonics: f'''' is known in closed form.
Eigen::Vector2d curve(double t, double T) {
  const double th = kTwoPi * t / T;
  return {3.0 * std::cos(th) + 0.5 * std::sin(2.0 * th), -2.0 * std::sin(th) + 0.3 * std::cos(3.0 * th)};
}

std::vector<Eigen::Vector2d> samples(int n, double T) {
  std::vector<Eigen::Vector2d> y;
  for (int i = 0; i < n; ++i) y.push_back(curve(T * i / n, T));
  return y;
}

TEST(PeriodicSpline, PassesThroughTheSamplesAndRepeats) {
  const double T = 2.0;
  const PeriodicSpline s(samples(16, T), T);
  for (int i = 0; i < 16; ++i) {
    EXPECT_LT((s.at(T * i / 16) - curve(T * i / 16, T)).norm(), 1e-12) << i;
  }
  for (double t : {0.13, 0.77, 1.99}) {
    EXPECT_LT((s.at(t + 3 * T) - s.at(t)).norm(), 1e-12);
    EXPECT_LT((s.at(t - T) - s.at(t)).norm(), 1e-12);
  }
}

// The error bound (5/384) h^4 max|f''''| of cubic spline interpolation, and its h^4 rate: doubling
// N cuts the error about 16 times.
TEST(PeriodicSpline, ErrorFollowsTheFourthOrderBound) {
  const double T = 1.0;
  // |f''''| <= (2 pi / T)^4 (3 + 0.5 * 16) per x and (2 + 0.3 * 81) per y.
  const double w4 = std::pow(kTwoPi / T, 4);
  const double bound4 = w4 * std::hypot(3.0 + 8.0, 2.0 + 0.3 * 81.0);
  double previous = 0.0;
  for (int n : {32, 64, 128}) {
    const PeriodicSpline s(samples(n, T), T);
    double worst = 0.0;
    for (int i = 0; i < 20 * n; ++i) {
      const double t = T * (i + 0.37) / (20 * n);
      worst = std::max(worst, (s.at(t) - curve(t, T)).norm());
    }
    const double h = T / n;
    EXPECT_LT(worst, 5.0 / 384.0 * std::pow(h, 4) * bound4) << n;
    if (previous > 0.0) {
      EXPECT_GT(previous / worst, 12.0) << n;
      EXPECT_LT(previous / worst, 20.0) << n;
    }
    previous = worst;
  }
}

// The derivative against central differences of the spline itself (it is C1, so they agree to
// O(d^2)) and against the curve's own derivative (O(h^3)).
TEST(PeriodicSpline, DerivativeMatchesDifferencesAndTheCurve) {
  const double T = 1.0;
  const PeriodicSpline s(samples(128, T), T);
  const double d = 1e-6;
  for (int i = 0; i < 300; ++i) {
    const double t = T * (i + 0.41) / 300;
    const Eigen::Vector2d fd = (s.at(t + d) - s.at(t - d)) / (2 * d);
    EXPECT_LT((s.derivativeAt(t) - fd).norm(), 1e-5 * (1.0 + fd.norm())) << t;
    const Eigen::Vector2d exact = (curve(t + d, T) - curve(t - d, T)) / (2 * d);
    EXPECT_LT((s.derivativeAt(t) - exact).norm(), 1e-2) << t;
  }
  EXPECT_LT((s.derivativeAt(0.25) - s.derivativeAt(2.25)).norm(), 1e-12);
}

TEST(PeriodicSpline, RefusesTooFewOrBadSamples) {
  EXPECT_THROW(PeriodicSpline(samples(2, 1.0), 1.0), std::invalid_argument);
  EXPECT_THROW(PeriodicSpline(samples(8, 1.0), 0.0), std::invalid_argument);
  std::vector<Eigen::Vector2d> y = samples(8, 1.0);
  y[3].x() = std::nan("");
  EXPECT_THROW(PeriodicSpline(y, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace ballcloth::model
