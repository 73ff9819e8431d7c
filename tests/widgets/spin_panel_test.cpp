#include "widgets/spin_panel.h"

#include <gtest/gtest.h>

#include <QPushButton>
#include <cmath>
#include <numbers>

namespace ballcloth::widgets {
namespace {

// Closed form for the ideal B (docs/model.md section 6): w = omega / (2 pi f),
// C = R sqrt(w^2 + 2w), and the inverse (1/k) B^-1 turns the circle into two sinusoids of
// amplitude |(1/k) B^-1 (C cos, -C sin)| = 2 C / (sqrt(3) k).
double closedFormP(double omegaDegPerS, double fHz, double R, double k) {
  const double w = omegaDegPerS * std::numbers::pi / 180.0 / (2.0 * std::numbers::pi * fHz);
  const double C = R * std::sqrt(w * w + 2.0 * w);
  return 2.0 * C / (std::sqrt(3.0) * k);
}

TEST(SpinPanel, WaitsForTheFitThenShowsThePlan) {
  SpinPanel panel;
  EXPECT_FALSE(panel.plan().ok);
  panel.setLinearMap(model::LinearMap{1.2, model::idealB()}, 30.0);
  panel.setTarget(10.0, 0.5);
  ASSERT_TRUE(panel.plan().ok) << panel.plan().error;
  EXPECT_NEAR(panel.plan().PMm, closedFormP(10.0, 0.5, 30.0, 1.2), 1e-9);
  EXPECT_TRUE(panel.plan().fits);
  EXPECT_TRUE(panel.useSuggestedFButton()->isHidden());
}

TEST(SpinPanel, WarnsWhenPExceedsTheTravelAndOffersTheLowestFThatFits) {
  SpinPanel panel;
  panel.setLinearMap(model::LinearMap{1.2, model::idealB()}, 30.0);
  panel.setTarget(60.0, 0.3);
  ASSERT_TRUE(panel.plan().ok);
  ASSERT_FALSE(panel.plan().fits);
  EXPECT_GT(closedFormP(60.0, 0.3, 30.0, 1.2), 20.0);
  EXPECT_FALSE(panel.useSuggestedFButton()->isHidden());
  panel.useSuggestedFButton()->click();
  EXPECT_TRUE(panel.plan().fits);
  const double f = panel.plan().request.fHz;
  EXPECT_LE(closedFormP(60.0, f, 30.0, 1.2), 20.0 + 1e-9);
  EXPECT_GT(closedFormP(60.0, f - 0.01, 30.0, 1.2), 20.0);  // the lowest at 0.01 Hz resolution
}

}  // namespace
}  // namespace ballcloth::widgets
