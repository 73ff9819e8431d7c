#include "device/run/cycle_figures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ballcloth::device {
namespace {

Eigen::Quaterniond aboutZ(double deg) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(deg * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()));
}

// A ball spinning at 8 deg/s sampled at 50 Hz: every cycle of 2 s turns it 16 deg, boundaries
// between samples included, and the final figures average the last five cycles.
TEST(CycleFigures, MeasuresEachCyclesRotationAndError) {
  CycleFigures f;
  long completed = 0;
  for (int i = 0; i <= 50 * 13 + 7; ++i) {
    const double t = 0.013 + i * 0.02;
    const double error = fixedCyclePosition(t, 2.0).index < 3 ? 2.0 : 0.5;
    if (f.add(t, fixedCyclePosition(t, 2.0), aboutZ(8.0 * t), error)) {
      ++completed;
      if (f.last().index > 0) {
        EXPECT_NEAR(f.last().rotationDeg, 16.0, 1e-9);
      }
    }
  }
  EXPECT_EQ(completed, 6);
  EXPECT_EQ(f.completed(), 6);
  EXPECT_NEAR(f.finalSpinDegPerS(), 8.0, 1e-9);
  EXPECT_NEAR(f.finalTrackingErrorMm(), (2 * 2.0 + 3 * 0.5) / 5.0, 1e-9);
}

TEST(CycleFigures, FewerThanOneCycleUsesEverything) {
  CycleFigures f;
  for (int i = 0; i < 20; ++i) f.add(i * 0.02, {}, aboutZ(-3.0 * i * 0.02), 1.5);
  EXPECT_EQ(f.completed(), 0);
  EXPECT_NEAR(f.finalSpinDegPerS(), -3.0, 1e-9);
  EXPECT_NEAR(f.finalTrackingErrorMm(), 1.5, 1e-12);
}

TEST(CycleFigures, FixedPositionsOfANonRepeatingOrbitAreOneCycle) {
  EXPECT_EQ(fixedCyclePosition(123.0, std::numeric_limits<double>::infinity()).index, 0);
  EXPECT_EQ(fixedCyclePosition(4.0, 2.0).index, 2);
  EXPECT_EQ(fixedCyclePosition(3.9999999999, 2.0).index, 2);  // within the 1 ns of rounding
}

}  // namespace
}  // namespace ballcloth::device
