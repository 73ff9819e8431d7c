#include "widgets/panels/sweep_panel.h"

#include <gtest/gtest.h>

#include <QComboBox>
#include <QLineEdit>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>

namespace ballcloth::widgets {
namespace {

TEST(SweepPanel, StartsWithThePapersSweepAsTheCliDoes) {
  SweepPanel panel;
  panel.setOutputFolder(QStringLiteral("/tmp/sweeps"));  // the app gives its data folder
  const std::optional<SweepStart> s = panel.start();
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->request.targetsDegPerS, device::paperSweepTargets());
  EXPECT_EQ(s->request.repeats, 3);
  EXPECT_DOUBLE_EQ(s->request.fHz, 0.5);
  EXPECT_EQ(s->request.cycles, 4);
  EXPECT_EQ(s->request.loops, device::SweepLoops::kOpen);
  EXPECT_EQ(s->benchPreset, "ideal");
}

TEST(SweepPanel, StartEmitsWhatTheInputsSay) {
  SweepPanel panel;
  panel.setOutputFolder(QStringLiteral("/tmp/sweeps"));
  panel.setTargets(QStringLiteral("0.5 , 2,10"));
  panel.setRepeats(2);
  panel.setCycles(1);
  panel.setLoops(device::SweepLoops::kBoth);
  panel.setBenchPreset(QStringLiteral("paper"));
  QSignalSpy started(&panel, &SweepPanel::startRequested);
  QTest::mouseClick(panel.startButton(), Qt::LeftButton);
  ASSERT_EQ(started.count(), 1);
  const auto s = started.takeFirst().at(0).value<SweepStart>();
  EXPECT_EQ(s.request.targetsDegPerS, (std::vector<double>{0.5, 2.0, 10.0}));
  EXPECT_EQ(s.request.repeats, 2);
  EXPECT_EQ(s.request.cycles, 1);
  EXPECT_EQ(s.request.loops, device::SweepLoops::kBoth);
  EXPECT_EQ(s.benchPreset, "paper");
  EXPECT_EQ(panel.caption("paper"),
            QStringLiteral("simulated bench, preset paper: a calibrated model, not data"));
}

TEST(SweepPanel, RefusesATargetThatIsNotARateAndNamesIt) {
  SweepPanel panel;
  panel.setOutputFolder(QStringLiteral("/tmp/sweeps"));
  QSignalSpy started(&panel, &SweepPanel::startRequested);
  for (const char* bad : {"1, -2", "1, 0", "nan", "1;2"}) {
    panel.setTargets(QString::fromLatin1(bad));
    QTest::mouseClick(panel.startButton(), Qt::LeftButton);
    EXPECT_TRUE(panel.status().startsWith(QStringLiteral("Targets: \""))) << bad;
  }
  panel.setTargets(QStringLiteral("1"));
  panel.setOutputFolder(QString());
  QTest::mouseClick(panel.startButton(), Qt::LeftButton);
  EXPECT_TRUE(panel.status().startsWith(QStringLiteral("Output folder:")));
  EXPECT_EQ(started.count(), 0);
}

TEST(SweepPanel, RunningLocksTheInputsAndTheProgressSaysWhichRun) {
  SweepPanel panel;
  panel.setRunning(true);
  EXPECT_FALSE(panel.startButton()->isEnabled());
  EXPECT_TRUE(panel.cancelButton()->isEnabled());
  EXPECT_FALSE(panel.findChild<QLineEdit*>(QStringLiteral("sweepTargets"))->isEnabled());
  EXPECT_FALSE(panel.findChild<QComboBox*>(QStringLiteral("sweepBench"))->isEnabled());
  panel.setProgress(0, 12);
  EXPECT_EQ(panel.progressBar()->text(), QStringLiteral("run 1 of 12"));
  panel.setProgress(5, 12);
  EXPECT_EQ(panel.progressBar()->value(), 5);
  EXPECT_EQ(panel.progressBar()->text(), QStringLiteral("run 6 of 12"));
  panel.setProgress(12, 12);
  EXPECT_EQ(panel.progressBar()->text(), QStringLiteral("12 runs done"));
  panel.setProgress(7, 12);
  panel.setRunning(false);  // stopped short
  EXPECT_EQ(panel.progressBar()->text(), QStringLiteral("7 of 12 runs"));
  EXPECT_TRUE(panel.startButton()->isEnabled());
  EXPECT_FALSE(panel.cancelButton()->isEnabled());
}

TEST(SweepPanel, TheFiguresAreScaledToThePanelsWidth) {
  SweepPanel panel;
  panel.resize(400, 900);
  panel.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
  QImage radius(900, 560, QImage::Format_RGB32);
  radius.fill(Qt::white);
  {
    QPainter p(&radius);
    p.fillRect(100, 100, 300, 200, Qt::blue);
  }
  QImage spin = radius.mirrored(true, false);
  panel.setFigures(radius, spin);
  const QImage shown = panel.shownRadius();
  ASSERT_FALSE(shown.isNull());
  EXPECT_LE(shown.width(), panel.width());
  EXPECT_GT(shown.width(), panel.width() / 2);
  EXPECT_NEAR(double(shown.height()) / shown.width(), 560.0 / 900.0, 0.01);
  panel.resize(panel.minimumSizeHint().width(), 900);
  ASSERT_TRUE(QTest::qWaitFor([&] { return panel.width() < 400; }, 5000));
  EXPECT_LE(panel.shownSpin().width(), panel.width());
  EXPECT_LT(panel.shownSpin().width(), shown.width());
  panel.setFigures(QImage(), QImage());
  EXPECT_TRUE(panel.shownRadius().isNull());
}

}  // namespace
}  // namespace ballcloth::widgets
