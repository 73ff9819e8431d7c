#include "widgets/panels/parameters_panel.h"

#include <gtest/gtest.h>

#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QElapsedTimer>
#include <QTest>
#include <memory>

namespace ballcloth::widgets {
namespace {

constexpr int kFitTimeoutMs = 30000;

model::Params withA(double a) {
  model::Params p;
  p.a = a;
  return p;
}

TEST(ParametersPanel, FitsInTheBackgroundAndMatchesTheModel) {
  ParametersPanel panel;
  QSignalSpy finished(&panel, &ParametersPanel::fitFinished);
  panel.fitNow();
  QTRY_VERIFY_WITH_TIMEOUT(!panel.fitting() && panel.fit(), kFitTimeoutMs);
  ASSERT_TRUE(panel.fit()->ok);
  EXPECT_TRUE(panel.fitIsCurrent());
  const model::LinearFit reference = model::fitLinearMap(model::Params{});
  EXPECT_EQ(panel.fit()->map.k, reference.map.k);
  EXPECT_EQ(panel.fit()->map.B, reference.map.B);
  EXPECT_GE(finished.count(), 1);
}

// A fine grid (161 x 161 inputs, ~0.5 s of solving) shows a determinate bar that counts the
// inputs; Cancel stops the fit, and the previous k and B stay, shown and in use.
TEST(ParametersPanel, ShowsProgressAndCancelKeepsThePreviousFit) {
  ParametersPanel panel;
  panel.fitNow();
  QTRY_VERIFY_WITH_TIMEOUT(!panel.fitting() && panel.fit(), kFitTimeoutMs);
  const model::LinearFit old = *panel.fit();
  ASSERT_TRUE(old.ok);
  const auto* label = panel.findChild<QLabel*>(QStringLiteral("fitResult"));
  ASSERT_NE(label, nullptr);
  const QString oldText = label->text();
  EXPECT_TRUE(oldText.contains(QString::number(old.map.k, 'f', 4)));

  QSignalSpy finished(&panel, &ParametersPanel::fitFinished);
  panel.setParams(withA(90.0));
  ASSERT_FALSE(panel.setGrid(model::Grid{20.0, 0.25}));  // starts the slow fit
  ASSERT_TRUE(panel.fitting());
  auto* bar = panel.findChild<QProgressBar*>(QStringLiteral("fitProgress"));
  auto* cancel = panel.findChild<QPushButton*>(QStringLiteral("cancelFit"));
  ASSERT_NE(bar, nullptr);
  ASSERT_NE(cancel, nullptr);
  EXPECT_TRUE(cancel->isVisible() || !panel.isVisible());
  QTRY_VERIFY_WITH_TIMEOUT(bar->maximum() == 161 * 161 && bar->value() > 0, kFitTimeoutMs);
  EXPECT_LT(bar->value(), bar->maximum());
  cancel->click();
  QTRY_VERIFY_WITH_TIMEOUT(!panel.fitting(), kFitTimeoutMs);
  EXPECT_EQ(finished.count(), 0) << "a cancel is not news for the rest of the program";
  ASSERT_TRUE(panel.fit());
  EXPECT_EQ(panel.fit()->map.k, old.map.k);
  EXPECT_EQ(panel.fit()->map.B, old.map.B);
  EXPECT_EQ(panel.fitParams().a, 75.0);
  EXPECT_FALSE(panel.fitIsCurrent());
  EXPECT_EQ(label->text(), oldText);
  const auto* status = panel.findChild<QLabel*>(QStringLiteral("fitStatus"));
  ASSERT_NE(status, nullptr);
  EXPECT_TRUE(status->text().contains(QStringLiteral("cancelled"))) << status->text().toStdString();
  EXPECT_TRUE(status->text().contains(QStringLiteral("a = 75.0 mm"))) << status->text().toStdString();

  // The next fit, on the bench grid again, replaces the old one.
  ASSERT_FALSE(panel.setGrid(model::Grid{}));
  QTRY_VERIFY_WITH_TIMEOUT(!panel.fitting() && panel.fitIsCurrent(), kFitTimeoutMs);
  EXPECT_EQ(panel.fit()->map.k, model::fitLinearMap(withA(90.0)).map.k);
  EXPECT_EQ(finished.count(), 1);
}

// An edit during a fit cancels it and fits the new geometry; a failed fit keeps the old map.
TEST(ParametersPanel, AnEditSupersedesARunningFitAndABadGridIsRefused) {
  ParametersPanel panel;
  ASSERT_FALSE(panel.setGrid(model::Grid{20.0, 0.25}));
  ASSERT_TRUE(panel.fitting());
  panel.setParams(withA(90.0));
  panel.fitNow();
  QTRY_VERIFY_WITH_TIMEOUT(!panel.fitting() && panel.fitIsCurrent(), kFitTimeoutMs);
  EXPECT_EQ(panel.fitParams().a, 90.0);
  EXPECT_TRUE(panel.setGrid(model::Grid{20.0, 3.0}).has_value());
  EXPECT_EQ(panel.grid().step, 0.25);
}

// Deleting the panel mid-fit cancels the fit instead of waiting for it.
TEST(ParametersPanel, DestroyingThePanelCancelsItsFit) {
  auto panel = std::make_unique<ParametersPanel>();
  ASSERT_FALSE(panel->setGrid(model::Grid{40.0, 0.1}));  // 801 x 801: tens of seconds
  QTest::qWait(50);
  QElapsedTimer timer;
  timer.start();
  panel.reset();
  EXPECT_LT(timer.elapsed(), 2000);
}

}  // namespace
}  // namespace ballcloth::widgets
