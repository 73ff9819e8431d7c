#include "widgets/panels/spin_panel.h"

#include <gtest/gtest.h>

#include <QCheckBox>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QTest>
#include <cmath>
#include <numbers>

#include "device/run/run_plan.h"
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

// The panel on the geometry p with the map fitted to it.
void showFittedMap(SpinPanel& panel, const model::Params& p) {
  const model::LinearFit fit = model::fitLinearMap(p);
  ASSERT_TRUE(fit.ok);
  panel.setParams(p);
  panel.setLinearMap(fit.map, p.R);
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

// The closed loop's state as the label shows it: counting, and below the noise floor, where the
// loop holds its circle and the label says so in the warning colour with the floor and the noise.
TEST(SpinPanel, TheLoopStateSaysWhenTheTargetIsBelowTheNoiseFloor) {
  SpinPanel panel;
  auto* label = panel.findChild<QLabel*>(QStringLiteral("loopStatus"));
  ASSERT_NE(label, nullptr);
  device::SessionController c;
  c.kind = "spin_rate";
  c.CMm = 0.77;
  c.fHz = 0.5;
  c.efficiency = 1.0;
  c.updates = 4;
  c.skipped = 2;
  c.noiseFloorDegPerS = 0.0912;
  c.gyroNoiseDps = 0.303;
  panel.showLoopStatus(c);
  EXPECT_TRUE(label->text().contains(QStringLiteral("4 cycles counted, 2 not")))
      << label->text().toStdString();
  EXPECT_FALSE(label->text().contains(QStringLiteral("noise floor:")))
      << label->text().toStdString();
  EXPECT_TRUE(label->styleSheet().isEmpty());
  c.belowNoiseFloor = true;
  c.updates = 0;
  c.skipped = 6;
  panel.showLoopStatus(c);
  const QString text = label->text();
  EXPECT_TRUE(text.contains(QStringLiteral("Below the noise floor"))) << text.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("0.091 °/s"))) << text.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("0.30 °/s"))) << text.toStdString();
  EXPECT_FALSE(text.contains(QStringLiteral("Waiting"))) << text.toStdString();
  EXPECT_FALSE(label->styleSheet().isEmpty());
  panel.showLoopStatus(std::nullopt);
  EXPECT_TRUE(label->text().isEmpty());
}

// "Exact inverse": the plan is made off the UI thread, its input lands on the circle (checked by
// a cold solve here), the panel shows its figures and asks runs for the exact inverse.
TEST(SpinPanel, ExactInverseCheckboxPlansThroughTheExactInverse) {
  SpinPanel panel;
  const model::Params p;
  showFittedMap(panel, p);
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

// An identified model that departs from the fitted map: a smaller k and a ball that spins at 0.6
// of the plan, with a 40 ms servo lag.
device::IdentifiedModel identifiedModel() {
  device::IdentifiedModel m;
  m.map = {0.70, model::idealB()};
  m.kModel = 0.72;
  m.spinEfficiency = 0.6;
  m.lagS = 0.04;
  m.session = "excite-session";
  return m;
}

const QLabel* label(const SpinPanel& panel, const char* name) {
  return panel.findChild<QLabel*>(QString::fromLatin1(name));
}

// With an identified model the panel's figures are the run's: P of the circle for the target over
// the spin efficiency on the identified k (the closed form), the travel check, the warning and
// the suggested f agree with device::resolvePlan() on the same model, and switching back restores
// the fitted map's figures.
TEST(SpinPanel, AnIdentifiedModelShowsThePlanTheRunWillExecute) {
  SpinPanel panel;
  const model::Params p;
  panel.setParams(p);
  panel.setLinearMap(model::LinearMap{0.72, model::idealB()}, p.R);
  panel.setTarget(10.0, 0.5);
  ASSERT_TRUE(panel.plan().ok);
  EXPECT_TRUE(panel.plan().fits) << "on the fitted map 10 deg/s at 0.5 Hz fits";
  EXPECT_TRUE(label(panel, "identifiedModelNote")->isHidden());
  const QString nominalTable = label(panel, "spinResult")->text();
  const QString nominalWarning = label(panel, "spinWarning")->text();

  const device::IdentifiedModel id = identifiedModel();
  panel.setIdentifiedModel(id);
  ASSERT_TRUE(panel.plan().ok) << panel.plan().error;
  EXPECT_NEAR(panel.plan().PMm, closedFormP(10.0 / 0.6, 0.5, 30.0, 0.70), 1e-9);
  EXPECT_GT(panel.plan().PMm, 20.0);
  EXPECT_FALSE(panel.plan().fits);
  EXPECT_EQ(panel.runPlan().spinDegPerS, 10.0) << "the run asks for the target";
  const device::ResolvedPlan refused = device::resolvePlan(panel.runPlan(), id, p, 20.0);
  EXPECT_FALSE(refused.ok);
  ASSERT_TRUE(refused.travel.has_value());
  EXPECT_DOUBLE_EQ(refused.travel->PMm, panel.plan().PMm);

  // What the operator reads: the model, the compensated rate, the lead, the travel warning for the
  // target and the lowest f that fits.
  const QLabel* note = label(panel, "identifiedModelNote");
  EXPECT_FALSE(note->isHidden());
  const QLocale l;
  const QString text = note->text();
  EXPECT_TRUE(
      text.contains(QStringLiteral("Plans with the identified model (k %1, spin efficiency %2)")
                        .arg(l.toString(0.70, 'f', 4), l.toString(0.6, 'f', 3))))
      << text.toStdString();
  EXPECT_TRUE(
      text.contains(QStringLiteral("To spin the ball at %1 °/s, the circle is planned for %2 °/s")
                        .arg(l.toString(10.0, 'f', 1), l.toString(10.0 / 0.6, 'f', 1))))
      << text.toStdString();
  const double leadMs = device::lagAdvanceS(0.5, 0.04) * 1e3;
  EXPECT_TRUE(text.contains(QStringLiteral("%1 ms ahead").arg(l.toString(leadMs, 'f', 0))))
      << text.toStdString();
  const QString warning = label(panel, "spinWarning")->text();
  EXPECT_TRUE(warning.contains(
      QStringLiteral("P = %1 mm exceeds the travel").arg(l.toString(panel.plan().PMm, 'f', 1))))
      << warning.toStdString();
  EXPECT_TRUE(warning.contains(QStringLiteral("for 10 °/s use f")));
  const QString table = label(panel, "spinResult")->text();
  EXPECT_NE(table, nominalTable);
  EXPECT_TRUE(table.contains(QString::number(panel.plan().amplitudeMm[0], 'f', 2)))
      << table.toStdString();
  // The ball is expected to turn the target's angle per cycle, 10 deg/s / 0.5 Hz, not the 33.33°
  // of the planned circle.
  EXPECT_TRUE(table.contains(QStringLiteral("20.00°"))) << table.toStdString();
  EXPECT_FALSE(table.contains(QStringLiteral("33.33°"))) << table.toStdString();

  // The suggested f fits the compensated plan, and the run then is not refused.
  ASSERT_FALSE(panel.useSuggestedFButton()->isHidden());
  panel.useSuggestedFButton()->click();
  ASSERT_TRUE(panel.plan().fits);
  const double f = panel.runPlan().fHz;
  EXPECT_GT(f, 0.5);
  EXPECT_LE(closedFormP(10.0 / 0.6, f, 30.0, 0.70), 20.0 + 1e-9);
  EXPECT_GT(closedFormP(10.0 / 0.6, f - 0.01, 30.0, 0.70), 20.0);
  const device::ResolvedPlan runs = device::resolvePlan(panel.runPlan(), id, p, 20.0);
  ASSERT_TRUE(runs.ok) << runs.error;
  EXPECT_DOUBLE_EQ(runs.reference.amplitudeMm, panel.plan().CMm);
  EXPECT_TRUE(panel.useSuggestedFButton()->isHidden());

  // Back to the fitted map.
  panel.setIdentifiedModel(std::nullopt);
  EXPECT_TRUE(label(panel, "identifiedModelNote")->isHidden());
  EXPECT_NEAR(panel.plan().PMm, closedFormP(10.0, f, 30.0, 0.72), 1e-9);
  panel.setTarget(10.0, 0.5);
  EXPECT_TRUE(panel.plan().fits);
  EXPECT_EQ(label(panel, "spinResult")->text(), nominalTable);
  EXPECT_EQ(label(panel, "spinWarning")->text(), nominalWarning);
}

// The exact inverse, with an identified model, inverts the compensated circle on the identified map
// (as the run does).
TEST(SpinPanel, TheExactInverseOfAnIdentifiedModelUsesItsMap) {
  SpinPanel panel;
  const model::Params p;
  showFittedMap(panel, p);
  panel.setTarget(5.0, 0.5);
  panel.setIdentifiedModel(identifiedModel());
  panel.setExactInverse(true);
  QTRY_VERIFY_WITH_TIMEOUT(panel.exactPlan().has_value(), 20000);
  ASSERT_TRUE(panel.exactPlan()->ok) << panel.exactPlan()->error;
  EXPECT_EQ(panel.exactPlan()->plan->map().k, 0.70);
  EXPECT_NEAR(panel.exactPlan()->plan->orbit().amplitudeMm, panel.plan().CMm, 1e-12);
  const device::ResolvedPlan run = device::resolvePlan(panel.runPlan(), identifiedModel(), p, 20.0);
  ASSERT_TRUE(run.ok) << run.error;
  EXPECT_DOUBLE_EQ(run.reference.amplitudeMm, panel.plan().CMm);
}

}  // namespace
}  // namespace ballcloth::widgets
