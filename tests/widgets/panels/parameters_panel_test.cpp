// The parameters panel on its own: it asks for fits and files and shows what it is told. The test
// plays the fitter and the calibration store through the panel's signals and show...() slots (the
// app's FitService and CalibrationStore are tested with the panel in tests/app/gui).
#include "widgets/panels/parameters_panel.h"

#include <gtest/gtest.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTest>

namespace ballcloth::widgets {
namespace {

model::Params withA(double a) {
  model::Params p;
  p.a = a;
  return p;
}

model::LinearFit okFit(double k) {
  model::LinearFit fit;
  fit.ok = true;
  fit.status = model::FitStatus::kOk;
  fit.map = model::LinearMap{k, Eigen::Matrix2d::Identity()};
  fit.inputs = 121;
  fit.solved = 121;
  return fit;
}

model::LinearFit cancelledFit() {
  model::LinearFit fit;
  fit.status = model::FitStatus::kCancelled;
  fit.error = "cancelled";
  return fit;
}

struct ShownPanel {
  ParametersPanel panel;
  QLabel* result = nullptr;
  QLabel* status = nullptr;
  QProgressBar* bar = nullptr;
  QPushButton* cancel = nullptr;

  ShownPanel() {
    panel.show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(&panel));
    result = panel.findChild<QLabel*>(QStringLiteral("fitResult"));
    status = panel.findChild<QLabel*>(QStringLiteral("fitStatus"));
    bar = panel.findChild<QProgressBar*>(QStringLiteral("fitProgress"));
    cancel = panel.findChild<QPushButton*>(QStringLiteral("cancelFit"));
    EXPECT_TRUE(result && status && bar && cancel);
    panel.fitNow();  // ends the edit pause of the start-up geometry, as the app does
  }
};

// An edit is passed on at once and fitted after the edit pause; fitNow() and a new grid ask at
// once, with the panel's geometry and grid; a bad geometry or grid asks for nothing.
TEST(ParametersPanel, AsksForAFitOfWhatIsEdited) {
  ParametersPanel panel;
  QSignalSpy changed(&panel, &ParametersPanel::paramsChanged);
  QSignalSpy requested(&panel, &ParametersPanel::fitRequested);
  panel.setParams(withA(90.0));
  ASSERT_EQ(changed.count(), 1);
  EXPECT_EQ(changed.at(0).at(0).value<model::Params>().a, 90.0);
  EXPECT_EQ(requested.count(), 0) << "the fit waits for the edit pause";
  EXPECT_FALSE(panel.fitIsCurrent());
  ASSERT_TRUE(requested.wait(5000)) << "the edit pause ended without a request";
  EXPECT_EQ(requested.at(0).at(0).value<model::Params>().a, 90.0);

  panel.fitNow();
  ASSERT_EQ(requested.count(), 2);
  ASSERT_FALSE(panel.setGrid(model::Grid{20.0, 0.25}));
  ASSERT_EQ(requested.count(), 3);
  const auto grid = requested.at(2).at(1).value<model::Grid>();
  EXPECT_EQ(grid.step, 0.25);
  EXPECT_EQ(requested.at(2).at(0).value<model::Params>().a, 90.0);

  EXPECT_TRUE(panel.setGrid(model::Grid{20.0, 3.0}).has_value());
  EXPECT_EQ(panel.grid().step, 0.25);
  const int before = requested.count();
  panel.findChild<QDoubleSpinBox*>(QStringLiteral("paramClothA"))->setValue(50.0);  // A < a
  EXPECT_EQ(panel.params().A, model::Params{}.A) << "the last good geometry stays";
  EXPECT_EQ(changed.count(), 1);
  panel.fitNow();
  ASSERT_EQ(requested.count(), before + 1);
  EXPECT_EQ(requested.at(before).at(0).value<model::Params>().A, model::Params{}.A);
}

// While a fit runs: the bar counts inputs, Cancel asks once; a cancel keeps the previous k and B
// and says so; the next fit replaces them.
TEST(ParametersPanel, ShowsARunningFitItsCancelAndItsResult) {
  ShownPanel s;
  ParametersPanel& panel = s.panel;
  QSignalSpy cancelRequested(&panel, &ParametersPanel::fitCancelRequested);
  EXPECT_EQ(s.result->text(), QStringLiteral("No fit yet."));
  EXPECT_FALSE(s.cancel->isVisible());

  panel.showFitStarted(panel.params());
  EXPECT_TRUE(panel.fitting());
  EXPECT_TRUE(s.cancel->isVisible());
  EXPECT_TRUE(s.cancel->isEnabled());
  EXPECT_TRUE(s.bar->isVisible());
  EXPECT_TRUE(s.status->text().startsWith(QStringLiteral("Fitting k and B for a = 75.0 mm")))
      << s.status->text().toStdString();
  panel.showFitProgress(3, 10);
  EXPECT_EQ(s.bar->maximum(), 10);
  EXPECT_EQ(s.bar->value(), 3);
  panel.showFitFinished(okFit(0.7123), panel.params());
  EXPECT_FALSE(panel.fitting());
  EXPECT_FALSE(s.cancel->isVisible());
  EXPECT_FALSE(s.bar->isVisible());
  EXPECT_TRUE(s.result->text().startsWith(QStringLiteral("k = 0.7123")))
      << s.result->text().toStdString();
  EXPECT_TRUE(panel.fitIsCurrent());

  panel.setParams(withA(90.0));
  panel.fitNow();
  panel.showFitStarted(panel.params());
  s.cancel->click();
  s.cancel->click();  // disabled after the first
  EXPECT_EQ(cancelRequested.count(), 1);
  EXPECT_FALSE(s.cancel->isEnabled());
  panel.showFitFinished(cancelledFit(), panel.params());
  EXPECT_FALSE(panel.fitting());
  ASSERT_TRUE(panel.fit());
  EXPECT_EQ(panel.fit()->map.k, 0.7123);
  EXPECT_EQ(panel.fitParams().a, 75.0);
  EXPECT_FALSE(panel.fitIsCurrent());
  EXPECT_TRUE(s.result->text().startsWith(QStringLiteral("k = 0.7123")));
  EXPECT_TRUE(s.status->text().contains(QStringLiteral("cancelled")))
      << s.status->text().toStdString();
  EXPECT_TRUE(s.status->text().contains(QStringLiteral("a = 75.0 mm")))
      << s.status->text().toStdString();

  panel.showFitStarted(panel.params());
  panel.showFitFinished(okFit(0.6), panel.params());
  EXPECT_EQ(panel.fitParams().a, 90.0);
  EXPECT_TRUE(panel.fitIsCurrent());
  EXPECT_TRUE(s.result->text().startsWith(QStringLiteral("k = 0.6000")));
}

TEST(ParametersPanel, ShowsWhatTheCalibrationStoreReports) {
  ShownPanel s;
  ParametersPanel& panel = s.panel;
  QSignalSpy changed(&panel, &ParametersPanel::calibrationChanged);
  device::dxl::FingertipCalibration c;
  c.fingers[0].zeroTicks = 1234;
  c.fingers[1].sign = -1;
  c.fingers[1].mmPerTick = 0.0125;
  panel.showCalibrationLoaded(QStringLiteral("/bench/cal.json"), c);
  EXPECT_EQ(changed.count(), 1);
  EXPECT_EQ(panel.calibration().fingers[0].zeroTicks, 1234);
  EXPECT_EQ(panel.calibration().fingers[1].sign, -1);
  EXPECT_DOUBLE_EQ(panel.calibration().fingers[1].mmPerTick, 0.0125);
  const auto texts = [&] {
    QStringList all;
    for (const QLabel* l : panel.findChildren<QLabel*>()) all << l->text();
    return all.join(QLatin1Char('|'));
  };
  EXPECT_TRUE(texts().contains(QStringLiteral("Loaded /bench/cal.json")));
  panel.showCalibrationLoadFailed(QStringLiteral("/bench/x.json"), QStringLiteral("no such file"));
  EXPECT_TRUE(texts().contains(QStringLiteral("Could not load /bench/x.json: no such file")));
  EXPECT_EQ(panel.calibration().fingers[0].zeroTicks, 1234) << "a failed load changes nothing";
  panel.showCalibrationSaved(QStringLiteral("/bench/y.json"));
  EXPECT_TRUE(texts().contains(QStringLiteral("Saved /bench/y.json")));
  panel.showCalibrationSaveFailed(QStringLiteral("/ro/y.json"), QStringLiteral("read-only"));
  EXPECT_TRUE(texts().contains(QStringLiteral("Could not save /ro/y.json: read-only")));
}

}  // namespace
}  // namespace ballcloth::widgets
