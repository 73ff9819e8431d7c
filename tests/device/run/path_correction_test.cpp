#include "device/run/path_correction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ballcloth::device {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// A path of a few harmonics, written in closed form at any phase.
Eigen::Vector2d harmonics(double phase) {
  return {1.5 + 2.0 * std::cos(kTwoPi * phase) - 0.7 * std::sin(kTwoPi * 3.0 * phase + 0.4),
          -0.5 + 1.2 * std::sin(kTwoPi * phase + 1.0) + 0.3 * std::cos(kTwoPi * 7.0 * phase)};
}

PathCorrection sampled(long n, double shift = 0.0) {
  PathCorrection c(n, 2);
  for (long j = 0; j < n; ++j) c.row(j) = harmonics((j + 0.5) / n + shift).transpose();
  return c;
}

// The shift reads the path later by a fraction of the period, exactly for every harmonic the bins
// hold, with odd and even counts and shifts of either sign and of more than a period.
TEST(PathCorrection, ShiftPeriodicMatchesTheClosedForm) {
  for (long n : {64L, 65L, 128L}) {
    for (double shift : {0.013, -0.2, 0.5, 1.37}) {
      const PathCorrection got = shiftPeriodic(sampled(n), shift);
      EXPECT_LT((got - sampled(n, shift)).cwiseAbs().maxCoeff(), 1e-12) << n << ", " << shift;
    }
  }
}

// A shift by whole bins turns the rows round, and a shift by nothing is the path itself.
TEST(PathCorrection, ShiftByWholeBinsRotatesTheRows) {
  PathCorrection c(16, 2);
  for (long j = 0; j < 16; ++j) c.row(j) << std::sin(0.3 * j * j), std::cos(1.7 * j);  // arbitrary
  const PathCorrection got = shiftPeriodic(c, 3.0 / 16.0);
  for (long j = 0; j < 16; ++j) {
    EXPECT_LT((got.row(j) - c.row((j + 3) % 16)).norm(), 1e-12) << j;
  }
  EXPECT_EQ(shiftPeriodic(c, 0.0), c);
}

// The response the convergence check uses is what the smoothing does to a pure harmonic, measured
// on the path itself.
TEST(PathCorrection, SmoothingResponseIsTheFiltersGainOnEachHarmonic) {
  const long n = 64;
  const double sigma = 1.5;
  EXPECT_NEAR(smoothingResponse(n, sigma, 0), 1.0, 1e-15);
  for (long m : {1L, 3L, 10L, 20L, 32L}) {
    PathCorrection c(n, 2);
    for (long j = 0; j < n; ++j) {
      c.row(j) << std::cos(kTwoPi * m * j / n), std::sin(kTwoPi * m * j / n);
    }
    const PathCorrection s = smoothPeriodic(c, sigma);
    // The gain on a cosine, read at bin 0 (where it is 1).
    EXPECT_NEAR(s(0, 0), smoothingResponse(n, sigma, m), 1e-12) << m;
    // Real and even: a symmetric kernel turns no phase.
    EXPECT_NEAR(s(0, 1), 0.0, 1e-12) << m;
  }
  EXPECT_LT(smoothingResponse(n, sigma, 20), 0.02);
}

TEST(PathCorrection, CorrectionAtInterpolatesBetweenBinsPeriodically) {
  PathCorrection c(4, 2);
  c << 0, 0, 1, 10, 2, 20, 3, 30;
  EXPECT_LT((correctionAt(c, 0.125) - Eigen::Vector2d(0, 0)).norm(), 1e-15);
  EXPECT_LT((correctionAt(c, 0.25) - Eigen::Vector2d(0.5, 5)).norm(), 1e-15);
  // Between the last bin and the first, across the period's end.
  EXPECT_LT((correctionAt(c, 0.0) - Eigen::Vector2d(1.5, 15)).norm(), 1e-15);
  EXPECT_LT((correctionAt(c, 1.0) - correctionAt(c, 0.0)).norm(), 1e-15);
}

}  // namespace
}  // namespace ballcloth::device
