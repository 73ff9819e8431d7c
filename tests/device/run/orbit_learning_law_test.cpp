#include "device/run/orbit_learning_law.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ballcloth::device {
namespace {

constexpr int kBins = 64;

PathLimits ellipseLimits(double amplitudeMm) {
  PathLimits l;
  l.reference.resize(kBins, 2);
  for (int j = 0; j < kBins; ++j) {
    const double th = 2.0 * std::numbers::pi * (j + 0.5) / kBins;
    l.reference.row(j) << amplitudeMm * std::cos(th), amplitudeMm * std::sin(th);
  }
  l.periodS = 2.0;
  return l;
}

// A synthetic plant that reaches 80 % of the command one bin late, plus a constant offset:
// iterating the law drives the error well below where it started, and noise stays small.
TEST(OrbitLearningLaw, ConvergesOnASyntheticLaggingPlant) {
  const PathLimits limits = ellipseLimits(10.0);
  OrbitLearningLaw law(0.5, 5.0, limits);
  PathCorrection c = PathCorrection::Zero(kBins, 2);
  const auto errorOf = [&](const PathCorrection& applied) {
    PathCorrection e(kBins, 2);
    for (int j = 0; j < kBins; ++j) {
      const int lagged = (j + kBins - 1) % kBins;
      const Eigen::RowVector2d measured =
          0.8 * (limits.reference.row(lagged) + applied.row(lagged)) + Eigen::RowVector2d(0.3, -0.2);
      e.row(j) = limits.reference.row(j) - measured;
    }
    return e;
  };
  const double first = errorOf(c).rowwise().norm().mean();
  for (int k = 0; k < 30; ++k) c = law.update(c, errorOf(c)).next;
  const double last = errorOf(c).rowwise().norm().mean();
  EXPECT_LT(last, 0.2 * first) << first << " -> " << last;
  EXPECT_EQ(law.updates(), 30);
}

// The Q-filter keeps white noise from building up: the correction learned from pure noise stays
// a fraction of the noise.
TEST(OrbitLearningLaw, NoiseDoesNotBuildUp) {
  OrbitLearningLaw law(1.0, 5.0, ellipseLimits(10.0));
  PathCorrection c = PathCorrection::Zero(kBins, 2);
  unsigned state = 12345;
  const auto noise = [&] {
    state = state * 1103515245u + 12345u;
    return ((state >> 8) % 2001) / 1000.0 - 1.0;  // uniform in [-1, 1] mm
  };
  for (int k = 0; k < 50; ++k) {
    PathCorrection e(kBins, 2);
    for (int j = 0; j < kBins; ++j) e.row(j) << 0.1 * noise(), 0.1 * noise();
    c = law.update(c, e - c).next;  // a plant that cancels the correction: e = n - c
  }
  EXPECT_LT(c.rowwise().norm().maxCoeff(), 0.1);
}

// A correction that would push a finger past the travel is scaled back into it.
TEST(OrbitLearningLaw, KeepsTheInputWithinTheTravel) {
  PathLimits limits = ellipseLimits(17.0);
  OrbitLearningLaw law(1.0, 20.0, limits);
  PathCorrection e = limits.reference;  // asks to double the orbit
  const LearningDecision d = law.update(PathCorrection::Zero(kBins, 2), e);
  EXPECT_TRUE(d.saturated);
  EXPECT_LT(d.scale, 1.0);
  EXPECT_TRUE(law.feasible(d.next));
  EXPECT_NE(d.message.find("travel"), std::string::npos) << d.message;
}

TEST(OrbitLearningLaw, TheCorrectionIsLimited) {
  OrbitLearningLaw law(1.0, 0.5, ellipseLimits(5.0));
  PathCorrection e = PathCorrection::Constant(kBins, 2, 3.0);
  const LearningDecision d = law.update(PathCorrection::Zero(kBins, 2), e);
  EXPECT_LE(d.peakMm, 0.5 + 1e-12);
  EXPECT_TRUE(d.saturated);
}

TEST(OrbitLearningLaw, RefusesABadGain) {
  EXPECT_THROW(OrbitLearningLaw(0.0, 5.0, ellipseLimits(5.0)), std::invalid_argument);
  EXPECT_THROW(OrbitLearningLaw(1.5, 5.0, ellipseLimits(5.0)), std::invalid_argument);
}

}  // namespace
}  // namespace ballcloth::device
