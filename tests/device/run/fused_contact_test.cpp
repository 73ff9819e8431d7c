#include "device/run/fused_contact.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <stdexcept>

namespace ballcloth::device {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kDtS = 0.02;  // 50 Hz

// The true contact point: a circle of 10 mm at f.
Eigen::Vector2d circle(double tS, double fHz) {
  return {10.0 * std::cos(kTwoPi * fHz * tS), 10.0 * std::sin(kTwoPi * fHz * tS)};
}

// The filter's error on a circle that the gyro sees rho of while the kinematic contact is exact,
// in closed form: with alpha = 1 - exp(-dt / tau) and z = exp(i w dt),
//   Xcf - Xc = (1 - alpha)(1 - 1/z)(rho - 1) / (1 - (1 - alpha)/z) Xc.
double slipLeakage(double fHz, double tauS, double rho) {
  const double alpha = 1.0 - std::exp(-kDtS / tauS);
  const std::complex<double> zInv = std::polar(1.0, -kTwoPi * fHz * kDtS);
  return std::abs((1.0 - alpha) * (1.0 - zInv) * (rho - 1.0) / (1.0 - (1.0 - alpha) * zInv));
}

// When the gyro's steps and the kinematic contact tell the same story, the fused estimate is that
// story exactly, whatever the time constant.
TEST(FusedContact, AgreeingEstimatesPassUnchanged) {
  for (double tau : {0.01, 0.05, 2.0}) {
    FusedContact f(tau);
    f.start(circle(0.0, 0.5));
    for (int i = 1; i <= 500; ++i) {
      const double t = i * kDtS;
      f.add(kDtS, circle(t, 0.5) - circle(t - kDtS, 0.5), circle(t, 0.5));
      ASSERT_LT((f.contact() - circle(t, 0.5)).norm(), 1e-9) << tau << ", " << t;
    }
  }
}

// A ball that rolls 90 % of its contact path (the gyro reads 0.9 of it), judged against the true
// circle: the fused estimate's error is the closed-form leakage of the slip through the gyro's
// band, small at the orbit's frequencies and growing towards the corner, while the gyro's own
// estimate is 10 % off.
TEST(FusedContact, SlipLeaksOnlyAboveTheCorner) {
  const double rho = 0.9;
  for (double fHz : {0.2, 0.5, 2.0}) {
    FusedContact f;
    f.start(circle(0.0, fHz));
    double largest = 0.0;
    for (int i = 1; i <= 3000; ++i) {
      const double t = i * kDtS;
      f.add(kDtS, rho * (circle(t, fHz) - circle(t - kDtS, fHz)), circle(t, fHz));
      if (t > 10.0) largest = std::max(largest, (f.contact() - circle(t, fHz)).norm());
    }
    const double expected = 10.0 * slipLeakage(fHz, FusedContact::kDefaultTimeConstantS, rho);
    std::printf("[figure] slip 0.9 at %.1f Hz: fused error %.3f mm (closed form %.3f), gyro 1 mm\n",
                fHz, largest, expected);
    EXPECT_NEAR(largest, expected, 1e-6 + 1e-6 * expected) << fHz;
  }
  EXPECT_LT(10.0 * slipLeakage(0.5, FusedContact::kDefaultTimeConstantS, rho), 0.16);
}

// White noise on the kinematic contact (a servo reading's resolution) comes through reduced to
// sqrt(alpha / (2 - alpha)) of itself (the variance of the first-order recursion), measured against
// the true contact point.
TEST(FusedContact, AveragesTheKinematicNoise) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double sigma = 0.1;
  FusedContact f;
  f.start(circle(0.0, 0.5));
  double sum = 0.0;
  long n = 0;
  for (int i = 1; i <= 200000; ++i) {
    const double t = i * kDtS;
    const Eigen::Vector2d noisy =
        circle(t, 0.5) + sigma * Eigen::Vector2d(normal(rng), normal(rng));
    f.add(kDtS, circle(t, 0.5) - circle(t - kDtS, 0.5), noisy);
    if (i > 100) {
      sum += (f.contact() - circle(t, 0.5)).squaredNorm() / 2.0;
      ++n;
    }
  }
  const double alpha = 1.0 - std::exp(-kDtS / FusedContact::kDefaultTimeConstantS);
  const double expected = sigma * std::sqrt(alpha / (2.0 - alpha));
  EXPECT_NEAR(std::sqrt(sum / n), expected, 0.01 * expected);
  EXPECT_LT(expected, 0.5 * sigma);
}

// A sample without a kinematic contact takes the gyro's step alone; a long pause (no gyro step)
// ends at the kinematic contact.
TEST(FusedContact, RunsOnTheGyroWhenTheKinematicIsMissing) {
  FusedContact f(0.05);
  f.start({1, 1});
  f.add(kDtS, {0.5, -0.25}, std::nullopt);
  EXPECT_EQ(f.contact(), Eigen::Vector2d(1.5, 0.75));
  f.add(5.0, {0, 0}, Eigen::Vector2d(4, 4));
  EXPECT_LT((f.contact() - Eigen::Vector2d(4, 4)).norm(), 1e-30 + 3.0 * std::exp(-100.0));
  f.add(0.0, {0.1, 0}, Eigen::Vector2d(-9, -9));  // no time: the gyro's step, no pull
  EXPECT_LT((f.contact() - Eigen::Vector2d(4.1, 4)).norm(), 1e-12);
}

TEST(FusedContact, RefusesABadTimeConstant) {
  EXPECT_THROW(FusedContact(0.0), std::invalid_argument);
  EXPECT_THROW(FusedContact(std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace ballcloth::device
