#include "device/run/truth_figures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ballcloth::device {
namespace {

constexpr double kPeriodS = 2.0;
constexpr double kDtS = 0.02;

// A truth whose contact point stands offsetMm to the side of the reference and whose ball turns
// about the vertical at rateDegPerS.
PlantTruth truthAt(double tS, const Eigen::Vector2d& XcrMm, double offsetMm, double rateDegPerS) {
  PlantTruth t;
  t.XcMm = XcrMm + Eigen::Vector2d(0.0, offsetMm);
  t.xGMm = Eigen::Vector3d(t.XcMm.x(), t.XcMm.y(), -37.0);
  t.Q = Eigen::Quaterniond(
      Eigen::AngleAxisd(rateDegPerS * tS * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()));
  return t;
}

Eigen::Vector2d circle(double tS) {
  const double phase = 2.0 * std::numbers::pi * tS / kPeriodS;
  return {10.0 * std::cos(phase), -10.0 * std::sin(phase)};
}

TEST(TruthFigures, NoTruthGivesNoFigures) {
  const TruthFigures f(kPeriodS);
  EXPECT_FALSE(f.summary().has_value());
}

// The figures are those of the true ball: a contact point 1.5 mm off the reference everywhere is a
// tracking error of 1.5 mm, overall and in the last cycles; a ball turning at 7 deg/s about the
// vertical spins at 7 deg/s, whatever the reference does.
TEST(TruthFigures, JudgeTheTrueContactAndTheTrueBall) {
  TruthFigures f(kPeriodS);
  for (int i = 0; i <= 500; ++i) {
    const double t = i * kDtS;
    f.add(t, fixedCyclePosition(t, kPeriodS), circle(t), truthAt(t, circle(t), 1.5, 7.0));
  }
  const auto s = f.summary();
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(s->trackingErrorMm, 1.5, 1e-12);
  EXPECT_NEAR(s->trackingErrorFinalMm, 1.5, 1e-12);
  ASSERT_TRUE(s->hasPose);
  EXPECT_NEAR(s->spinRateFinalDegPerS, 7.0, 1e-9);
  EXPECT_NEAR(s->meanSpinDegPerS, 7.0, 1e-9);
  EXPECT_NEAR(s->netRotationDeg, 7.0 * 10.0, 1e-7);  // five whole cycles of 2 s
  EXPECT_NEAR(s->netAxis.z(), 1.0, 1e-12);
  EXPECT_EQ(f.samples(), 501);
}

// A truth read from an older session (the contact point alone) still scores the tracking, and
// says that it has no spin to report.
TEST(TruthFigures, ATruthWithoutAPoseScoresTheTrackingOnly) {
  TruthFigures f(kPeriodS);
  for (int i = 0; i <= 100; ++i) {
    const double t = i * kDtS;
    PlantTruth truth = truthAt(t, circle(t), 0.5, 30.0);
    truth.hasPose = false;
    truth.Q.coeffs().setConstant(std::nan(""));
    f.add(t, fixedCyclePosition(t, kPeriodS), circle(t), truth);
  }
  const auto s = f.summary();
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(s->trackingErrorMm, 0.5, 1e-12);
  EXPECT_FALSE(s->hasPose);
  EXPECT_EQ(s->netRotationDeg, 0.0);
  const nlohmann::json j = toJson(*s);
  EXPECT_TRUE(j.at("simulation_only").get<bool>());
  EXPECT_FALSE(j.contains("net_rotation_deg")) << j.dump();
}

}  // namespace
}  // namespace ballcloth::device
