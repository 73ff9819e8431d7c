// The simulated bench edited in the connection panel: it persists in the settings across
// restarts, reaches the simulated hand when it connects and is recorded in the run's session.json;
// a stored bench that no longer reads leaves the ideal; the editor speaks Japanese.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <QTranslator>
#include <memory>

#include "app/gui/app_settings.h"
#include "app/gui/main_window.h"
#include "app/gui/translation.h"
#include "device/recording/session_reader.h"
#include "device/run/run_controller.h"
#include "tests/app/gui/translation_support.h"
#include "widgets/panels/connection_panel.h"
#include "widgets/panels/physics_fit_box.h"
#include "widgets/panels/simulated_bench_editor.h"

namespace ballcloth::gui {
namespace {

constexpr int kTimeoutMs = 20000;

device::BenchModel editedBench() {
  device::BenchModel b = *device::benchPreset("paper");
  b.spinEfficiency = 0.6;
  b.a = 78.0;
  b.gyroBiasDps = {0.25, 0.0, -0.5};
  b.preset = "paper+overrides";
  return b;
}

// What a GUI that quit with this bench in the connection panel leaves in the settings file.
void saveBench(const QString& file, const device::BenchModel& bench) {
  AppSettings settings(file);
  widgets::ConnectionChoice c;
  c.bench = bench;
  settings.setConnection(c);
}

// The simulated hand, recording under dir.
GuiOptions simulatedRecordingIn(const QTemporaryDir& dir) {
  GuiOptions options;
  options.simulated = true;
  options.recordDir = dir.filePath(QStringLiteral("sessions")).toStdString();
  return options;
}

TEST(SimulatedBenchSettings, TheBenchPersistsAcrossRestarts) {
  QTemporaryDir dir;
  const QString file = dir.filePath(QStringLiteral("settings.ini"));
  saveBench(file, editedBench());
  AppSettings again(file);
  EXPECT_EQ(again.connection().bench, editedBench());
}

TEST(SimulatedBenchSettings, AStoredBenchThatNoLongerReadsLeavesTheIdeal) {
  QTemporaryDir dir;
  const QString file = dir.filePath(QStringLiteral("settings.ini"));
  {
    QSettings raw(file, QSettings::IniFormat);
    raw.setValue(QStringLiteral("connection/benchModel"), QStringLiteral(R"({"spin_efficiency": 7})"));
  }
  AppSettings settings(file);
  EXPECT_EQ(settings.connection().bench, device::BenchModel{});
}

TEST(SimulatedBenchSettings, TheEditedBenchReachesTheSimulatedHandAndItsSessionJson) {
  QTemporaryDir dir;
  const QString file = dir.filePath(QStringLiteral("settings.ini"));
  saveBench(file, editedBench());
  AppSettings settings(file);
  MainWindow w(simulatedRecordingIn(dir), settings);
  w.show();
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.controller().isConnected(); }, kTimeoutMs));
  // The restored window shows the bench, and the hand was made from it.
  widgets::SimulatedBenchEditor* editor = w.controlDock()->connection()->benchEditor();
  EXPECT_EQ(editor->presetChoice(), QStringLiteral("custom"));
  EXPECT_EQ(editor->bench(), editedBench());
  EXPECT_EQ(device::benchModelOf(w.controller().handOptions().simulated), editedBench());

  w.setMode(MainWindow::Mode::kSpin);
  w.requestStart();
  ASSERT_TRUE(QTest::qWaitFor(
      [&] {
        const HandController::RunInfo* run = w.controller().run();
        return w.controller().isRunning() && run != nullptr && !run->sessionDir.empty();
      },
      kTimeoutMs));
  const std::filesystem::path session = w.controller().run()->sessionDir;
  w.controller().stopRun();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !w.controller().isRunning(); }, kTimeoutMs));
  const device::RecordedSession recorded = device::readSession(session);
  ASSERT_TRUE(recorded.ok) << recorded.error;
  ASSERT_TRUE(recorded.manifest.ports);
  ASSERT_TRUE(recorded.manifest.ports->simulated);
  EXPECT_EQ(recorded.manifest.ports->simulated->bench, editedBench());
  w.controller().disconnectHand();
}

TEST(SimulatedBenchSettings, ConnectingSavesTheEditedBench) {
  QTemporaryDir dir;
  const QString file = dir.filePath(QStringLiteral("settings.ini"));
  AppSettings settings(file);
  MainWindow w(simulatedRecordingIn(dir), settings);
  w.show();
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.controller().isConnected(); }, kTimeoutMs));
  w.controller().disconnectHand();
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return !w.controller().isConnected() && !w.controller().isDisconnecting(); },
      kTimeoutMs));
  widgets::ConnectionPanel* panel = w.controlDock()->connection();
  auto* lag = panel->benchEditor()->findChild<QLineEdit*>(QStringLiteral("benchServoLag"));
  ASSERT_NE(lag, nullptr);
  lag->selectAll();
  QTest::keyClicks(lag, QStringLiteral("0.02"));
  QTest::mouseClick(panel->findChild<QWidget*>(QStringLiteral("connectButton")), Qt::LeftButton);
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.controller().isConnected(); }, kTimeoutMs));
  EXPECT_DOUBLE_EQ(w.controller().handOptions().simulated.bench.servoLagS, 0.02);
  EXPECT_EQ(AppSettings(file).connection().bench.preset, "ideal+overrides");
  EXPECT_DOUBLE_EQ(AppSettings(file).connection().bench.servoLagS, 0.02);
  w.controller().disconnectHand();
}

// The physics fit is offered while the simulated hand runs a physics bench, and only then.
TEST(SimulatedBenchSettings, ThePhysicsFitIsOfferedOnAPhysicsBenchOnly) {
  QTemporaryDir dir;
  AppSettings settings(dir.filePath(QStringLiteral("settings.ini")));
  MainWindow w(simulatedRecordingIn(dir), settings);
  w.show();
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.controller().isConnected(); }, kTimeoutMs));
  auto* fit = w.physicsFitBox()->findChild<QPushButton*>(QStringLiteral("physicsFitButton"));
  ASSERT_NE(fit, nullptr);
  EXPECT_FALSE(fit->isEnabled()) << "the ideal bench has no physics to fit";
  w.controller().disconnectHand();
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return !w.controller().isConnected() && !w.controller().isDisconnecting(); },
      kTimeoutMs));
  widgets::ConnectionPanel* panel = w.controlDock()->connection();
  panel->benchEditor()->setBench(*device::benchPreset("physics"));
  QTest::mouseClick(panel->findChild<QWidget*>(QStringLiteral("connectButton")), Qt::LeftButton);
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.controller().isConnected(); }, kTimeoutMs));
  EXPECT_EQ(w.controller().handOptions().simulated.bench.plant, device::PlantKind::kPhysics);
  EXPECT_TRUE(w.physicsFitBox()->available());
  EXPECT_TRUE(fit->isEnabled());
  w.controller().disconnectHand();
}

TEST(SimulatedBenchSettings, TheEditorSpeaksJapanese) {
  QString error;
  ASSERT_EQ(installTranslation(*qApp, QStringLiteral("ja"), &error), QStringLiteral("ja"))
      << error.toStdString();
  widgets::ConnectionPanel panel;
  widgets::SimulatedBenchEditor* editor = panel.benchEditor();
  editor->setBench(*device::benchPreset("paper"));
  const QString note = editor->findChild<QLabel*>(QStringLiteral("benchPresetNote"))->text();
  auto* lag = editor->findChild<QLineEdit*>(QStringLiteral("benchServoLag"));
  lag->selectAll();
  QTest::keyClicks(lag, QStringLiteral("3"));
  const QString refusal = editor->error();
  const QString preset = editor->findChild<QComboBox*>(QStringLiteral("benchPreset"))->itemText(1);
  removeTranslations();
  EXPECT_TRUE(note.contains(QStringLiteral("較正したモデル"))) << note.toStdString();
  EXPECT_TRUE(note.contains(QStringLiteral("データでもありません"))) << note.toStdString();
  EXPECT_TRUE(refusal.contains(QStringLiteral("サーボの遅れ"))) << refusal.toStdString();
  EXPECT_TRUE(refusal.contains(QStringLiteral("範囲外"))) << refusal.toStdString();
  EXPECT_TRUE(preset.contains(QStringLiteral("論文"))) << preset.toStdString();
}

TEST(SimulatedBenchSettings, ThePhysicsBenchSpeaksJapanese) {
  QString error;
  ASSERT_EQ(installTranslation(*qApp, QStringLiteral("ja"), &error), QStringLiteral("ja"))
      << error.toStdString();
  widgets::ConnectionPanel panel;
  widgets::SimulatedBenchEditor* editor = panel.benchEditor();
  editor->setBench(*device::benchPreset("physics"));
  const QString note = editor->findChild<QLabel*>(QStringLiteral("benchPresetNote"))->text();
  const QString why =
      editor->findChild<QLineEdit*>(QStringLiteral("benchSpinEfficiency"))->toolTip();
  auto* timestep = editor->findChild<QLineEdit*>(QStringLiteral("physics_timestep_s"));
  timestep->selectAll();
  QTest::keyClicks(timestep, QStringLiteral("1"));
  const QString refusal = editor->error();
  removeTranslations();
  EXPECT_TRUE(note.contains(QStringLiteral("データではありません"))) << note.toStdString();
  EXPECT_TRUE(why.contains(QStringLiteral("接触から生じる"))) << why.toStdString();
  EXPECT_TRUE(refusal.contains(QStringLiteral("時間刻み"))) << refusal.toStdString();
  EXPECT_TRUE(refusal.contains(QStringLiteral("範囲外"))) << refusal.toStdString();
}

}  // namespace
}  // namespace ballcloth::gui
