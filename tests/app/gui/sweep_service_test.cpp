// The Experiments tab's sweep: the real SweepService running the built ballcloth-cli sweep behind
// the real SweepPanel, on the ideal simulated bench. Checks what the operator sees: the progress
// bar advancing, Cancel stopping the runs and keeping the finished rows, the figures shown with
// something drawn in them, and the errors worded before anything is lost.
#include "app/gui/sweep_service.h"

#include <gtest/gtest.h>

#include <QFile>
#include <QProgressBar>
#include <QPushButton>
#include <QSet>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <filesystem>
#include <fstream>

#include "app/gui/translation.h"
#include "device/run/sweep_table.h"
#include "tests/app/gui/translation_support.h"
#include "widgets/panels/sweep_panel.h"

namespace ballcloth::gui {
namespace {

constexpr int kSweepTimeoutMs = 90000;

// Distinct colours of an image: a blank or one-colour figure has one or two.
int colours(const QImage& image) {
  QSet<QRgb> seen;
  const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
  for (int y = 0; y < rgb.height(); y += 2) {
    for (int x = 0; x < rgb.width(); x += 2) seen.insert(rgb.pixel(x, y));
  }
  return static_cast<int>(seen.size());
}

// Pixels that are not near white: the figure's axes, text and data.
double inkShare(const QImage& image) {
  const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
  long ink = 0;
  for (int y = 0; y < rgb.height(); ++y) {
    for (int x = 0; x < rgb.width(); ++x) {
      const QRgb c = rgb.pixel(x, y);
      if (qRed(c) + qGreen(c) + qBlue(c) < 600) ++ink;
    }
  }
  return double(ink) / (double(rgb.width()) * rgb.height());
}

device::SweepCsv csvOf(const QString& dir) {
  return device::readSweepCsv(std::filesystem::path(dir.toStdString()) / "sweep.csv");
}

// The panel and the service wired as the main window wires them, with the sweep's folder, time
// scale and parallelism the test's.
struct Bench {
  QTemporaryDir temp;
  SweepService service{QStringLiteral(BALLCLOTH_CLI_PATH)};
  widgets::SweepPanel panel;
  QString dir = temp.filePath(QStringLiteral("sweep"));
  double timeScale = 0.0;
  int parallel = 0;
  Bench() {
    panel.resize(420, 900);
    panel.setOutputFolder(temp.path());
    panel.setTargets(QStringLiteral("1, 5"));
    panel.setRepeats(1);
    panel.setCycles(1);
    connectSweepService(service, panel, [this](const widgets::SweepStart&) {
      SweepLaunch l;
      l.dir = dir;
      l.timeScale = timeScale;
      l.parallel = parallel;
      return l;
    });
  }
};

// The record folder of the 5 deg/s run is a file, so that run cannot record; one run at a time, so
// the 1 deg/s run finishes first.
void failTheFiveDegreeRun(Bench& b) {
  b.parallel = 1;
  std::filesystem::create_directories(b.dir.toStdString() + "/runs");
  std::ofstream(b.dir.toStdString() + "/runs/w5-open-1") << "not a folder\n";
}

TEST(SweepService, ASweepAdvancesTheProgressAndShowsBothFigures) {
  Bench b;
  QSignalSpy finished(&b.service, &SweepService::finished);
  std::vector<std::pair<int, int>> seen;
  QObject::connect(&b.service, &SweepService::progress,
                   [&](int done, int total) { seen.emplace_back(done, total); });
  QTest::mouseClick(b.panel.startButton(), Qt::LeftButton);
  EXPECT_TRUE(b.service.running());
  EXPECT_FALSE(b.panel.startButton()->isEnabled());
  EXPECT_TRUE(b.panel.cancelButton()->isEnabled());
  EXPECT_EQ(b.panel.progressBar()->text(), QStringLiteral("run 1 of 2"));
  ASSERT_TRUE(finished.wait(kSweepTimeoutMs));
  const auto outcome = finished.takeFirst().at(0).value<SweepOutcome>();
  EXPECT_EQ(outcome.error, QString());
  EXPECT_FALSE(outcome.cancelled);
  ASSERT_EQ(outcome.rows.size(), 2U);

  // Every run reported on its own, in order: 0, 1, 2 of 2.
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.front(), std::make_pair(0, 2));
  EXPECT_NE(std::find(seen.begin(), seen.end(), std::make_pair(1, 2)), seen.end());
  EXPECT_EQ(seen.back(), std::make_pair(2, 2));
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_EQ(b.panel.progressBar()->value(), 2);
  EXPECT_EQ(b.panel.progressBar()->maximum(), 2);
  EXPECT_EQ(b.panel.progressBar()->text(), QStringLiteral("2 runs done"));
  EXPECT_TRUE(b.panel.startButton()->isEnabled());
  EXPECT_FALSE(b.panel.cancelButton()->isEnabled());
  EXPECT_TRUE(b.panel.status().contains(b.dir)) << b.panel.status().toStdString();
  EXPECT_EQ(b.panel.lastSweepFolder(), b.dir);

  for (const QImage& shown : {b.panel.shownRadius(), b.panel.shownSpin()}) {
    ASSERT_FALSE(shown.isNull());
    EXPECT_LE(shown.width(), b.panel.width());  // scaled to fit the panel
    EXPECT_GT(colours(shown), 20);
    EXPECT_GT(inkShare(shown), 0.01);
  }
  EXPECT_NE(b.panel.shownRadius(), b.panel.shownSpin());

  // The CLI's own files, as `ballcloth-cli sweep` leaves them.
  const device::SweepCsv csv = csvOf(b.dir);
  ASSERT_TRUE(csv.ok) << csv.error;
  EXPECT_EQ(csv.rows.size(), 2U);
  for (const char* name : {"/sweep_radius.png", "/sweep_spin.png", "/sweep_radius.svg",
                           "/sweep_spin.svg"}) {
    EXPECT_TRUE(QFile::exists(b.dir + QLatin1String(name))) << name;
  }
}

// One run at a time in real time (2.5 s a run), so that Cancel after the first lands while the
// second runs.
TEST(SweepService, CancelStopsTheRunsAndKeepsTheFinishedRows) {
  Bench b;
  b.timeScale = 1.0;
  b.parallel = 1;
  QSignalSpy finished(&b.service, &SweepService::finished);
  QTest::mouseClick(b.panel.startButton(), Qt::LeftButton);
  ASSERT_TRUE(QTest::qWaitFor([&] { return b.panel.progressBar()->value() >= 1; },
                              kSweepTimeoutMs));
  EXPECT_EQ(b.panel.progressBar()->text(), QStringLiteral("run 2 of 2"));
  QTest::mouseClick(b.panel.cancelButton(), Qt::LeftButton);
  ASSERT_TRUE(finished.wait(kSweepTimeoutMs));
  const auto outcome = finished.takeFirst().at(0).value<SweepOutcome>();
  EXPECT_TRUE(outcome.cancelled);
  EXPECT_EQ(outcome.error, QString());
  ASSERT_EQ(outcome.rows.size(), 1U);
  EXPECT_DOUBLE_EQ(outcome.rows[0].targetDegPerS, 1.0);
  EXPECT_EQ(outcome.runsPlanned, 2);
  EXPECT_TRUE(b.panel.startButton()->isEnabled());
  EXPECT_FALSE(b.service.running());
  EXPECT_EQ(b.panel.status(), QStringLiteral("Cancelled: 1 of 2 runs kept in ") + b.dir);
  EXPECT_EQ(b.panel.progressBar()->value(), 1);
  EXPECT_EQ(b.panel.progressBar()->text(), QStringLiteral("1 of 2 runs"));
  const device::SweepCsv csv = csvOf(b.dir);
  ASSERT_TRUE(csv.ok) << csv.error;
  EXPECT_EQ(csv.rows.size(), 1U);
  EXPECT_FALSE(b.panel.shownRadius().isNull());
  EXPECT_GT(colours(b.panel.shownSpin()), 20);
}

TEST(SweepService, AFailedRunIsReportedAndTheFinishedRowsAreKept) {
  Bench b;
  failTheFiveDegreeRun(b);
  QSignalSpy finished(&b.service, &SweepService::finished);
  QTest::mouseClick(b.panel.startButton(), Qt::LeftButton);
  ASSERT_TRUE(finished.wait(kSweepTimeoutMs));
  const auto outcome = finished.takeFirst().at(0).value<SweepOutcome>();
  EXPECT_FALSE(outcome.cancelled);
  // Worded by the GUI from the sweep's data: the run, then why it failed.
  EXPECT_TRUE(outcome.error.startsWith(
      QStringLiteral("target 5 °/s, repeat 1 (open loop): Recording failed: ")))
      << outcome.error.toStdString();
  ASSERT_EQ(outcome.rows.size(), 1U);
  EXPECT_TRUE(b.panel.status().startsWith(QStringLiteral("The sweep stopped: ")))
      << b.panel.status().toStdString();
  EXPECT_TRUE(b.panel.status().contains(QStringLiteral("1 of 2 runs kept")))
      << b.panel.status().toStdString();
  EXPECT_FALSE(b.panel.shownRadius().isNull());
  EXPECT_TRUE(b.panel.startButton()->isEnabled());
}

// Under the Japanese translation the failed run is named and its failure worded in Japanese: the
// sweep child reports both as data (device/run/sweep_failure.h), not as the CLI's English.
TEST(SweepService, AFailedRunIsWordedInTheUisLanguage) {
  QString error;
  ASSERT_EQ(installTranslation(*qApp, QStringLiteral("ja"), &error), QStringLiteral("ja"))
      << error.toStdString();
  Bench b;
  failTheFiveDegreeRun(b);
  QSignalSpy finished(&b.service, &SweepService::finished);
  QTest::mouseClick(b.panel.startButton(), Qt::LeftButton);
  const bool ended = finished.wait(kSweepTimeoutMs);
  removeTranslations();
  ASSERT_TRUE(ended);
  const auto outcome = finished.takeFirst().at(0).value<SweepOutcome>();
  EXPECT_TRUE(outcome.error.startsWith(
      QStringLiteral("目標 5 °/s の 1 回目（開ループ）：記録に失敗しました：")))
      << outcome.error.toStdString();
  EXPECT_FALSE(outcome.error.contains(QStringLiteral("exited with status")))
      << outcome.error.toStdString();
  EXPECT_TRUE(b.panel.status().startsWith(QStringLiteral("スイープが停止しました: 目標 5 °/s")))
      << b.panel.status().toStdString();
}

TEST(SweepService, ABadTargetListIsRefusedByThePanelWithoutAStart) {
  Bench b;
  b.panel.setTargets(QStringLiteral("1, fast"));
  QSignalSpy started(&b.panel, &widgets::SweepPanel::startRequested);
  QTest::mouseClick(b.panel.startButton(), Qt::LeftButton);
  EXPECT_EQ(started.count(), 0);
  EXPECT_FALSE(b.service.running());
  EXPECT_TRUE(b.panel.startButton()->isEnabled());
  EXPECT_EQ(b.panel.status(), QStringLiteral("Targets: \"fast\" is not a rate above 0 deg/s."));
  b.panel.setTargets(QStringLiteral(" , "));
  QTest::mouseClick(b.panel.startButton(), Qt::LeftButton);
  EXPECT_EQ(started.count(), 0);
  EXPECT_TRUE(b.panel.status().startsWith(QStringLiteral("Targets: give at least one rate")));
}

TEST(SweepService, AnUnwritableFolderIsNamedAndNothingStarts) {
  Bench b;
  QFile blocker(b.temp.filePath(QStringLiteral("file")));
  ASSERT_TRUE(blocker.open(QIODevice::WriteOnly));
  blocker.close();
  b.dir = b.temp.filePath(QStringLiteral("file/sweep"));
  QTest::mouseClick(b.panel.startButton(), Qt::LeftButton);
  EXPECT_FALSE(b.service.running());
  EXPECT_TRUE(b.panel.startButton()->isEnabled());
  EXPECT_EQ(b.panel.status(), QStringLiteral("Output folder: cannot write into ") + b.dir +
                                  QStringLiteral("."));
}

TEST(SweepService, TheArgumentsAreTheCliSweepOfThePanel) {
  SweepLaunch l;
  l.request.targetsDegPerS = {0.06, 15};
  l.request.repeats = 5;
  l.request.cycles = 4;
  l.request.loops = device::SweepLoops::kBoth;
  l.benchPreset = "paper";
  l.dir = QStringLiteral("/tmp/s");
  const QStringList a = SweepService::arguments(l);
  const QString joined = a.join(QLatin1Char(' '));
  EXPECT_TRUE(joined.startsWith(QStringLiteral("sweep --simulated --spin-deg-s 0.06,15 "
                                               "--repeats 5 --f 0.5 --cycles 4 "
                                               "--closed-loop=both --bench-preset paper "
                                               "--time-scale 0")))
      << joined.toStdString();
  EXPECT_TRUE(joined.endsWith(QStringLiteral("--out /tmp/s --json"))) << joined.toStdString();
}

}  // namespace
}  // namespace ballcloth::gui
