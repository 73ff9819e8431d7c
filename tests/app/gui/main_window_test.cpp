// The main window on the simulated hand and on a recorded session, checked through real state and
// real pixels: the slider moves the ball in the rendered image, a spin demo records and plots both
// curves, a replay seek moves the view, Esc turns the torque off.
#include "app/gui/main_window.h"

#include <gtest/gtest.h>

#include <QFile>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

#include "app/gui/app_settings.h"
#include "app/gui/link_status.h"
#include "device/hand/bench_profile.h"
#include "device/recording/session_reader.h"
#include "device/run/run_controller.h"
#include "tests/app/gui/recorded_session_support.h"
#include "tests/support/bench_thread.h"
#include "widgets/panels/connection_panel.h"
#include "widgets/panels/manual_panel.h"
#include "widgets/panels/parameters_panel.h"
#include "widgets/panels/replay_timeline.h"
#include "widgets/panels/run_control.h"
#include "widgets/plots/orbit_plot.h"
#include "widgets/setup/bench_setup_wizard.h"
#include "widgets/setup/fingertip_zero_page.h"
#include "widgets/view3d/cloth_scene.h"
#include "widgets/view3d/cloth_view.h"

namespace ballcloth::gui {
namespace {

constexpr int kConnectTimeoutMs = 20000;

struct Fixture {
  QTemporaryDir dir;
  std::unique_ptr<AppSettings> settings;
  std::unique_ptr<MainWindow> window;

  explicit Fixture(GuiOptions options) {
    settings = std::make_unique<AppSettings>(dir.filePath(QStringLiteral("settings.ini")));
    if (options.recordDir.empty()) options.recordDir = dir.filePath(QStringLiteral("sessions")).toStdString();
    window = std::make_unique<MainWindow>(options, *settings);
    window->resize(1024, 640);
    window->show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(window.get()));
    EXPECT_TRUE(QTest::qWaitFor([&] { return window->controller().isConnected(); }, kConnectTimeoutMs));
  }
};

// Centroid of the ball's pixels: its red and yellow octants are the only warm, low-blue colours in
// the scene (the cloth and fingertips are blue, the orbits green and magenta, the background grey).
std::optional<QPointF> ballCentroid(const QImage& image, int* count = nullptr) {
  double sx = 0, sy = 0;
  int n = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      if (c.red() > 100 && c.blue() < 0.5 * c.red()) {
        sx += x;
        sy += y;
        ++n;
      }
    }
  }
  if (count) *count = n;
  if (n == 0) return std::nullopt;
  return QPointF(sx / n, sy / n);
}

QImage renderedView(MainWindow& w) {
  QCoreApplication::processEvents();
  return w.clothView()->grabFramebuffer();
}

TEST(MainWindow, MovingASliderResolvesTheEquilibriumAndMovesTheBallInTheImage) {
  GuiOptions options;
  options.simulated = true;
  Fixture f(options);
  MainWindow& w = *f.window;
  w.setMode(MainWindow::Mode::kManual);
  widgets::ManualPanel* manual = w.manualPanel();
  manual->setInput({0, 0});
  const model::Equilibrium eq0 = manual->equilibrium();
  ASSERT_TRUE(eq0.ok());
  int pixels0 = 0;
  const auto c0 = ballCentroid(renderedView(w), &pixels0);
  ASSERT_TRUE(c0) << "no ball pixels in the rendered view";
  ASSERT_GT(pixels0, 500);

  manual->slider(0)->setValue(150);  // z1 = 15 mm (0.1 mm per tick)
  const model::Equilibrium eq1 = manual->equilibrium();
  ASSERT_TRUE(eq1.ok());
  EXPECT_DOUBLE_EQ(eq1.u.x(), 15.0);
  // Independent check: a cold solve of the same input gives the same contact point.
  const model::Equilibrium cold = model::EquilibriumSolver(w.parametersPanel()->params()).solve(eq1.u);
  ASSERT_TRUE(cold.ok());
  EXPECT_LT((eq1.Xc - cold.Xc).norm(), 1e-6);
  // Raising z1 pushes the ball away from anchor 1, towards (+0.87, +0.50) (docs/model.md section 3).
  const Eigen::Vector2d moved = eq1.Xc - eq0.Xc;
  EXPECT_GT(moved.norm(), 1.0);
  EXPECT_GT(moved.normalized().dot(Eigen::Vector2d(0.87, 0.5)), 0.8);

  const auto c1 = ballCentroid(renderedView(w));
  ASSERT_TRUE(c1);
  const QPointF shift = *c1 - *c0;
  const QPointF projected = w.clothView()->project(eq1.xG) - w.clothView()->project(eq0.xG);
  ASSERT_GT(std::hypot(projected.x(), projected.y()), 3.0);
  EXPECT_GT(std::hypot(shift.x(), shift.y()), 3.0) << "the ball did not move on screen";
  const double cosine = (shift.x() * projected.x() + shift.y() * projected.y()) /
                        (std::hypot(shift.x(), shift.y()) * std::hypot(projected.x(), projected.y()));
  EXPECT_GT(cosine, 0.7) << "the ball moved the wrong way on screen";
}

TEST(MainWindow, SpinDemoRecordsSamplesAndTheXyPlotHoldsBothCurves) {
  GuiOptions options;
  options.simulated = true;
  options.demo = Demo::kSpin;
  options.spinDegPerS = 20.0;
  Fixture f(options);
  MainWindow& w = *f.window;
  widgets::OrbitPlot* plot = w.orbitPlot();
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return plot->visibleReferenceCount() > 50 && plot->visibleMeasuredCount() > 50; }, 60000))
      << "reference " << plot->visibleReferenceCount() << ", measured " << plot->visibleMeasuredCount();
  EXPECT_TRUE(w.controller().isRunning());
  EXPECT_TRUE(w.linkStatus()->recordingShown());
  const std::filesystem::path session = w.controller().run()->sessionDir;
  ASSERT_FALSE(session.empty());
  w.controller().stopRun();
  // The session closes on the device thread; Stop says so until it has.
  EXPECT_EQ(w.controller().runPhase(), HandController::RunPhase::kStopping);
  ASSERT_TRUE(QTest::qWaitFor([&] { return !w.controller().isRunning(); }, 10000));
  // The run's figures, those ballcloth-cli run --json reports, show once it has ended.
  auto* summary = w.findChild<QLabel*>(QStringLiteral("runSummary"));
  ASSERT_NE(summary, nullptr);
  EXPECT_TRUE(summary->isVisible());
  EXPECT_TRUE(summary->text().contains(QStringLiteral("Final spin rate: ")))
      << summary->text().toStdString();
  EXPECT_TRUE(summary->text().contains(QStringLiteral("the target of 20 °/s")))
      << summary->text().toStdString();
  EXPECT_TRUE(summary->text().contains(QStringLiteral("Final tracking error: ")));
  const device::RecordedSession recorded = device::readSession(session);
  ASSERT_TRUE(recorded.ok) << recorded.error;
  EXPECT_GT(recorded.samples.rows.size(), 50u);
  // The GUI records the hand as the CLI does (device/run/hand_record.h).
  ASSERT_TRUE(recorded.manifest.ports);
  EXPECT_EQ(recorded.manifest.ports->kind, device::HandKind::kSimulated);
  EXPECT_TRUE(recorded.manifest.ports->simulated);
}

TEST(MainWindow, EscapeIsTheEmergencyStopAndTurnsTheTorqueOff) {
  GuiOptions options;
  options.simulated = true;
  Fixture f(options);
  MainWindow& w = *f.window;
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.controller().status().torqueOn; }, 5000));
  // Esc is an application-wide shortcut: it needs one of our windows active, as at the bench.
  w.activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(&w));
  QTest::keyClick(w.manualPanel()->slider(1), Qt::Key_Escape);  // from whatever has focus
  // The stop is on its way to the hand (on its own thread): the run control says so at once,
  // before the UI thread has heard back.
  EXPECT_TRUE(w.controller().stopPending());
  EXPECT_EQ(w.runControl()->torqueText(),
            QStringLiteral("Emergency stop: turning the torque off…"));
  ASSERT_TRUE(QTest::qWaitFor([&] { return !w.controller().stopPending(); }, 5000));
  EXPECT_TRUE(w.controller().status().emergencyStopped);
  EXPECT_FALSE(w.controller().status().torqueOn);
  EXPECT_FALSE(w.controller().hand()->status().torqueOn);  // the hand itself, not only the label
  EXPECT_EQ(w.runControl()->torqueText(), QStringLiteral("Emergency stop: torque OFF"));
  // Torque stays off until the stop is reset.
  w.controller().setTorque(true);
  ASSERT_TRUE(QTest::qWaitFor([&] { return !w.controller().torquePending(); }, 5000));
  EXPECT_FALSE(w.controller().hand()->status().torqueOn);
}

// A main window replaying a short orbit run recorded for the test.
struct ReplayFixture {
  QTemporaryDir sessions;
  std::filesystem::path dir = recordOrbitSession(sessions.path().toStdString());
  std::unique_ptr<Fixture> window = std::make_unique<Fixture>([this] {
    GuiOptions options;
    options.replayDir = dir.string();
    return options;
  }());
};

TEST(MainWindow, ReplaySeeksToATimeAndTheViewFollows) {
  ReplayFixture r;
  ASSERT_FALSE(r.dir.empty());
  MainWindow& w = *r.window->window;
  device::Playback* replay = w.controller().playback();
  ASSERT_NE(replay, nullptr);
  EXPECT_NEAR(w.timeline()->durationS(), replay->durationS(), 1e-3);
  ASSERT_GT(replay->durationS(), 3.0);

  w.timeline()->seekSlider()->setValue(2000);  // 2.000 s
  // The row the view should show: the first at or after 2 s, read from the files themselves.
  const device::RecordedSession recorded = device::readSession(r.dir);
  ASSERT_TRUE(recorded.ok) << recorded.error;
  const auto& rows = recorded.samples.rows;
  const auto at = std::find_if(rows.begin(), rows.end(), [](const device::SessionRow& r) {
    return r.sample.tS >= 2.0 - 1e-12;  // where seek() puts the head
  });
  ASSERT_NE(at, rows.end());
  const device::SessionRow& expected = *at;
  ASSERT_TRUE(QTest::qWaitFor(
      [&] {
        const model::Equilibrium& shown = w.clothView()->equilibrium();
        return (shown.u - expected.sample.zMm).norm() < 0.05 && shown.ok();
      },
      5000))
      << "the view shows u = " << w.clothView()->equilibrium().u.transpose()
      << ", the recording at 2 s has " << expected.sample.zMm.transpose();
  EXPECT_NEAR(w.timeline()->timeS(), 2.0, 0.05);
  EXPECT_FALSE(replay->playing());  // a seek while paused shows one sample and stays paused
}

// The timeline's Play plays the recording at its pace, the plots fill, and a seek while playing
// clears them and plays on from the new time.
TEST(MainWindow, ReplayPlaysFromTheTimelineAndASeekPlaysOnFromThere) {
  ReplayFixture r;
  ASSERT_FALSE(r.dir.empty());
  MainWindow& w = *r.window->window;
  device::Playback* replay = w.controller().playback();
  ASSERT_NE(replay, nullptr);
  auto* play = w.timeline()->findChild<QToolButton*>(QStringLiteral("replayPlay"));
  ASSERT_NE(play, nullptr);
  ASSERT_FALSE(w.timeline()->playing());
  play->click();
  EXPECT_TRUE(replay->playing());
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.timeline()->timeS() > 0.5; }, 10000))
      << "the timeline stayed at " << w.timeline()->timeS() << " s";
  EXPECT_TRUE(w.timeline()->playing());
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.orbitPlot()->visibleMeasuredCount() > 10; }, 5000));

  std::optional<std::size_t> shownAtRestart;
  QObject::connect(&w.controller(), &HandController::replayRestarted,
                   [&] { shownAtRestart = w.orbitPlot()->visibleMeasuredCount(); });
  w.timeline()->seekSlider()->setValue(3000);  // 3.000 s
  EXPECT_TRUE(replay->playing()) << "a seek while playing plays on";
  EXPECT_GE(replay->positionS(), 3.0);
  ASSERT_TRUE(QTest::qWaitFor([&] { return shownAtRestart.has_value(); }, 5000));
  EXPECT_EQ(*shownAtRestart, 0u) << "the plots kept what was shown before the seek";
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.timeline()->timeS() >= 3.0; }, 5000));
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.orbitPlot()->visibleMeasuredCount() > 0; }, 5000));
  play->click();
  EXPECT_FALSE(replay->playing());
}

// A replay of a run with orbit learning draws the loop's commanded path, dashed, as the live run
// did: every sample in the XY plot's tail has its command, the legend has the third entry, and the
// plot's export holds the recorded Xcc_mm, Ycc_mm at each of its times.
TEST(MainWindow, AReplayOfALearningRunDrawsTheCommandedPath) {
  QTemporaryDir sessions;
  const std::filesystem::path dir = recordLearningOrbitSession(sessions.path().toStdString());
  ASSERT_FALSE(dir.empty());
  const device::RecordedSession recorded = device::readSession(dir);
  ASSERT_TRUE(recorded.ok) << recorded.error;
  ASSERT_TRUE(recorded.samples.hasCommand);
  const auto& rows = recorded.samples.rows;
  GuiOptions options;
  options.replayDir = dir.string();
  Fixture f(options);
  MainWindow& w = *f.window;
  device::Playback* replay = w.controller().playback();
  ASSERT_NE(replay, nullptr);
  widgets::OrbitPlot* plot = w.orbitPlot();
  replay->setSpeed(10.0);
  auto* play = w.timeline()->findChild<QToolButton*>(QStringLiteral("replayPlay"));
  ASSERT_NE(play, nullptr);
  play->click();
  // Played to the end and the last rows shown: the tail ends at the recording's last time.
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return !replay->playing() && w.timeline()->timeS() >= replay->durationS() - 1e-6; },
      20000))
      << "the timeline stayed at " << w.timeline()->timeS() << " s";
  ASSERT_TRUE(QTest::qWaitFor([&] { return plot->visibleCount() > 100; }, 5000));
  EXPECT_EQ(plot->visibleCommandCount(), plot->visibleCount());
  const std::vector<widgets::LegendEntry> legend = plot->legendEntries();
  ASSERT_EQ(legend.size(), 3u);
  EXPECT_EQ(legend[2].style, Qt::DashLine);

  const QString path = sessions.filePath(QStringLiteral("orbit.csv"));
  ASSERT_EQ(plot->exportCsv(path), "");
  QFile file(path);
  ASSERT_TRUE(file.open(QIODevice::ReadOnly | QIODevice::Text));
  const QStringList header = QString::fromUtf8(file.readLine()).trimmed().split(',');
  ASSERT_EQ(header, (QStringList{"t_s", "Xcr_mm", "Ycr_mm", "Xce_mm", "Yce_mm", "Xcc_mm",
                                 "Ycc_mm"}));
  std::size_t matched = 0;
  double largestCorrectionMm = 0.0;
  while (!file.atEnd()) {
    const QStringList cells = QString::fromUtf8(file.readLine()).trimmed().split(',');
    ASSERT_EQ(cells.size(), 7);
    const double tS = cells[0].toDouble();
    const auto row = std::find_if(rows.begin(), rows.end(), [&](const device::SessionRow& r) {
      return std::abs(r.sample.tS - tS) < 1e-6;
    });
    ASSERT_NE(row, rows.end()) << "no recorded row at " << tS << " s";
    ASSERT_TRUE(row->commandMm.has_value());
    // The export keeps 10 significant digits.
    EXPECT_NEAR(cells[5].toDouble(), row->commandMm->x(), 1e-8) << tS;
    EXPECT_NEAR(cells[6].toDouble(), row->commandMm->y(), 1e-8) << tS;
    largestCorrectionMm = std::max(largestCorrectionMm, (*row->commandMm - row->XcrMm).norm());
    ++matched;
  }
  EXPECT_EQ(matched, plot->visibleCount());
  EXPECT_GT(largestCorrectionMm, 0.1) << "the tail shows the learned path, not only the reference";
}

// Ctrl+2 looks straight down; the camera is saved on close and the next window starts with it.
TEST(MainWindow, TheTopViewShortcutAndTheSavedCameraSurviveARestart) {
  GuiOptions options;
  options.simulated = true;
  Fixture f(options);
  MainWindow& w = *f.window;
  w.activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(&w));
  QTest::keyClick(w.manualPanel()->slider(1), Qt::Key_2, Qt::ControlModifier);
  auto looksDown = [](const widgets::ClothView::CameraPose& p) {
    return (p.focalPoint - p.position).normalized().z() < -0.999;
  };
  ASSERT_TRUE(looksDown(w.clothView()->cameraPose()));
  w.close();
  ASSERT_TRUE(f.settings->cameraPose().has_value());
  MainWindow again(options, *f.settings);
  again.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&again));
  again.clothView()->grabFramebuffer();
  EXPECT_TRUE(looksDown(again.clothView()->cameraPose()));
  // Ctrl+1 goes back to the front view.
  again.activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(&again));
  QTest::keyClick(again.manualPanel()->slider(1), Qt::Key_1, Qt::ControlModifier);
  EXPECT_FALSE(looksDown(again.clothView()->cameraPose()));
  again.close();
}

QString writeProfile(const QTemporaryDir& dir, const std::string& servoPort) {
  device::BenchProfile p;
  p.servo = device::ProfilePort{servoPort, "", 57600};
  device::ProfileImu imu;
  imu.port = device::ProfilePort{"/nonexistent/imu", "", 0};
  imu.correction.mountRollDeg = 3.0;
  p.imu = imu;
  device::dxl::FingertipCalibration c;
  c.fingers[0].zeroTicks = 2100;
  p.calibration = c;
  const QString path = dir.filePath(QStringLiteral("bench-profile.json"));
  EXPECT_EQ(device::saveBenchProfile(path.toStdString(), p), "");
  return path;
}

// At start the last profile fills in the bench's settings, while the hand chosen stays.
TEST(MainWindow, TheLastBenchProfileOpensAtStartWithoutTakingTheHand) {
  QTemporaryDir dir;
  const QString profile = writeProfile(dir, "/nonexistent/servo-bus");
  AppSettings settings(dir.filePath(QStringLiteral("settings.ini")));
  settings.setBenchProfilePath(profile);
  GuiOptions options;
  options.simulated = true;
  options.recordDir = dir.filePath(QStringLiteral("sessions")).toStdString();
  MainWindow w(options, settings);
  w.show();
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.controller().isConnected(); }, kConnectTimeoutMs));
  EXPECT_EQ(w.controller().handOptions().kind, device::HandKind::kSimulated);
  EXPECT_EQ(w.profilePath(), profile);
  EXPECT_EQ(w.parametersPanel()->calibration().fingers[0].zeroTicks, 2100);
  EXPECT_DOUBLE_EQ(w.imuCorrection().mountRollDeg, 3.0);
  EXPECT_EQ(w.benchContext().servoPort, "/nonexistent/servo-bus");
  w.close();
}

// --profile connects the bench hand with it; a port that is not there fails the connect with the
// link, the port and what to do, in the UI's words.
TEST(MainWindow, AProfileAskedForConnectsTheBenchHandAndSaysWhichPortIsMissing) {
  QTemporaryDir dir;
  const QString profile = writeProfile(dir, "/nonexistent/servo-bus");
  AppSettings settings(dir.filePath(QStringLiteral("settings.ini")));
  GuiOptions options;
  options.profileFile = profile.toStdString();
  options.recordDir = dir.filePath(QStringLiteral("sessions")).toStdString();
  QString failure;
  MainWindow w(options, settings);
  QObject::connect(&w.controller(), &HandController::connectFailed,
                   [&](const QString& why) { failure = why; });
  w.show();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !failure.isEmpty(); }, kConnectTimeoutMs));
  EXPECT_TRUE(failure.startsWith(QStringLiteral("Servo bus on /nonexistent/servo-bus: "
                                                "/nonexistent/servo-bus does not exist")))
      << failure.toStdString();
  EXPECT_EQ(settings.benchProfilePath(), profile);
  w.close();
}

// The Bench set-up flow and the main window share the bench's servo bus: the zero page holds it
// (locked, torque on) between its steps, and the main window's connect of the bench hand on the
// pty bench gets it, both while the page is open (the page lets it go first) and after the flow
// was closed (which let it go already).
TEST(MainWindow, TheBenchHandConnectsAfterTheSetUpPagesLetThePortGo) {
  testing::BenchThread bench("gui-setup-connect");
  ASSERT_TRUE(bench.ok()) << bench.error();
  GuiOptions options;
  options.simulated = true;
  Fixture f(options);
  MainWindow& w = *f.window;
  widgets::BenchSetupContext& context = w.profiles().benchContext();
  context.servoPort = bench.servoLink();
  context.imuPort = bench.imuLink();
  w.openBenchSetup(widgets::BenchSetupWizard::kZeroPage);
  widgets::BenchSetupWizard* wizard = w.benchSetup();
  ASSERT_NE(wizard, nullptr);
  auto* zero =
      qobject_cast<widgets::FingertipZeroPage*>(wizard->page(widgets::BenchSetupWizard::kZeroPage));
  ASSERT_NE(zero, nullptr);
  const auto jog = [&] {
    zero->jogButton(0, 1.0)->click();
    EXPECT_TRUE(QTest::qWaitFor([&] { return !zero->busy(); }, 10000));
    EXPECT_TRUE(zero->statusText().startsWith(QStringLiteral("Finger 1 moved")))
        << zero->statusText().toStdString();
    EXPECT_TRUE(zero->holdsPort());
  };
  const auto disconnect = [&] {
    w.controller().disconnectHand();
    EXPECT_TRUE(QTest::qWaitFor([&] { return !w.controller().isDisconnecting(); }, 10000));
  };
  const auto connectBench = [&] {
    widgets::ConnectionChoice c;
    c.kind = device::HandKind::kSerial;
    c.serial.servoPort = bench.servoLink();
    c.serial.imuPort = bench.imuLink();
    w.connectionPanel()->setChoice(c);
    w.connectionPanel()->findChild<QPushButton*>(QStringLiteral("connectButton"))->click();
    EXPECT_TRUE(QTest::qWaitFor(
        [&] {
          return w.controller().isConnected() &&
                 w.controller().handOptions().kind == device::HandKind::kSerial;
        },
        30000))
        << w.statusMessage().toStdString();
    EXPECT_EQ(w.controller().status().servoLink, device::LinkState::kUp);
  };

  // The page is open and holds the bus: the connect waits for it to let go, then gets it.
  disconnect();  // the simulated hand the window started on
  jog();
  connectBench();
  EXPECT_FALSE(zero->holdsPort());
  EXPECT_TRUE(zero->statusText().contains(QStringLiteral("is free for the hand")))
      << zero->statusText().toStdString();

  // The flow closed after a step: the port is free by the time the hand connects.
  disconnect();
  jog();
  wizard->close();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !zero->holdsPort(); }, 10000));
  connectBench();
  disconnect();
}

}  // namespace
}  // namespace ballcloth::gui
