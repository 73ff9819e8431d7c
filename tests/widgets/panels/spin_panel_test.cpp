#include "widgets/panels/spin_panel.h"

#include <gtest/gtest.h>

#include <QCheckBox>
#include <QLabel>
#include <QPushButton>
#include <QTest>
#include <cmath>
#include <numbers>

#include "model/equilibrium_solver.h"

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

// "Exact inverse": the plan is made off the UI thread, its input lands on the circle (checked by
// a cold solve here), the panel shows its figures and asks runs for the exact inverse.
TEST(SpinPanel, ExactInverseCheckboxPlansThroughTheExactInverse) {
  SpinPanel panel;
  const model::Params p;
  const model::LinearFit fit = model::fitLinearMap(p);
  ASSERT_TRUE(fit.ok);
  panel.setParams(p);
  panel.setLinearMap(fit.map, p.R);
  panel.setTarget(30.0, 1.1);  // C = 11.9 mm
  EXPECT_EQ(panel.runPlan().inverse, device::InverseKind::kLinear);
  auto* box = panel.findChild<QCheckBox*>(QStringLiteral("exactInverse"));
  ASSERT_NE(box, nullptr);
  box->click();
  EXPECT_TRUE(panel.exactInverse());
  EXPECT_EQ(panel.runPlan().inverse, device::InverseKind::kExact);
  EXPECT_EQ(panel.runPlan().spinDegPerS, 30.0);
  EXPECT_EQ(panel.runPlan().fHz, 1.1);
  QTRY_VERIFY_WITH_TIMEOUT(panel.exactPlan().has_value(), 20000);
  const model::ExactPlan& exact = *panel.exactPlan();
  ASSERT_TRUE(exact.ok) << exact.error;
  const model::Equilibrium e = model::EquilibriumSolver(p).solve(exact.plan->inputAt(0.123));
  ASSERT_TRUE(e.ok());
  EXPECT_LT((e.Xc - panel.plan().contactAt(0.123)).norm(), 1e-4);
  const QLabel* result = nullptr;
  for (const QLabel* l : panel.findChildren<QLabel*>()) {
    if (l->text().contains(QStringLiteral("Exact input peaks"))) result = l;
  }
  ASSERT_NE(result, nullptr);
  EXPECT_TRUE(result->text().contains(QString::number(exact.plan->peakMm()[0], 'f', 2)));
  // A new target plans again; unchecking drops the exact plan.
  panel.setTarget(20.0, 1.1);
  EXPECT_FALSE(panel.exactPlan().has_value());
  QTRY_VERIFY_WITH_TIMEOUT(panel.exactPlan().has_value(), 20000);
  EXPECT_NEAR(panel.exactPlan()->plan->orbit().amplitudeMm, panel.plan().CMm, 1e-12);
  box->click();
  EXPECT_FALSE(panel.exactPlan().has_value());
  EXPECT_EQ(panel.runPlan().inverse, device::InverseKind::kLinear);
}

}  // namespace
}  // namespace ballcloth::widgets
