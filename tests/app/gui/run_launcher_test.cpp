// The run launcher on the simulated hand with real panels: a request waits for the hand and the
// fit, then starts the plan the panels show (spin rate, f and inverse; or the orbit), remembers it
// in the settings, and a --demo spin that exceeds the travel runs at the lowest f that fits.
#include "app/gui/run_launcher.h"

#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <memory>

#include "app/gui/app_settings.h"
#include "app/gui/hand_controller.h"
#include "device/run/run_controller.h"
#include "model/spin_plan.h"
#include "widgets/panels/orbit_panel.h"
#include "widgets/panels/parameters_panel.h"
#include "widgets/panels/spin_panel.h"

namespace ballcloth::gui {
namespace {

// The paper's fitted map for the default geometry, near enough for planning (docs/model.md 4.1).
const model::LinearMap kMap{0.72, model::idealB()};

class RunLauncherTest : public ::testing::Test {
 protected:
  RunLauncherTest()
      : settings_(dir_.filePath(QStringLiteral("settings.ini"))),
        launcher_(controller_, settings_, {&spin_, &orbit_, &parameters_},
                  dir_.filePath(QStringLiteral("sessions"))) {
    spin_.setLinearMap(kMap, parameters_.params().R);
  }
  ~RunLauncherTest() override { controller_.disconnectHand(); }

  void connectSimulated() {
    device::HandOptions o;
    o.kind = device::HandKind::kSimulated;
    controller_.connectHand(o);
    ASSERT_TRUE(QTest::qWaitFor([&] { return controller_.isConnected(); }, 10000));
  }
  const device::RunPlan& runningPlan() const { return controller_.run()->plan.plan; }
  // The device thread has planned the run asked for and started it (or refused it).
  bool started() {
    return QTest::qWaitFor(
               [&] { return controller_.runPhase() != HandController::RunPhase::kStarting; },
               10000) &&
           controller_.runPhase() == HandController::RunPhase::kRunning;
  }

  QTemporaryDir dir_;
  AppSettings settings_;
  HandController controller_;
  widgets::SpinPanel spin_;
  widgets::OrbitPanel orbit_;
  widgets::ParametersPanel parameters_;
  RunLauncher launcher_;
};

TEST_F(RunLauncherTest, ARequestWaitsForTheHandAndTheFitThenRunsTheSpinPanelsPlan) {
  spin_.setTarget(20.0, 0.8);
  ASSERT_TRUE(spin_.plan().fits);
  launcher_.request(RunMode::kSpin);
  EXPECT_TRUE(launcher_.pending());  // no hand yet
  connectSimulated();
  launcher_.tryStart();
  EXPECT_TRUE(launcher_.pending());  // no map yet
  EXPECT_FALSE(controller_.isRunning());
  launcher_.setLinearMap(kMap);
  EXPECT_FALSE(launcher_.pending());
  EXPECT_TRUE(controller_.isRunning());
  ASSERT_TRUE(started());
  EXPECT_TRUE(launcher_.runningSpin());
  EXPECT_EQ(runningPlan().kind, device::PlanKind::kSpin);
  EXPECT_DOUBLE_EQ(runningPlan().spinDegPerS, 20.0);
  EXPECT_DOUBLE_EQ(runningPlan().fHz, 0.8);
  EXPECT_EQ(runningPlan().inverse, device::InverseKind::kLinear);
  EXPECT_DOUBLE_EQ(settings_.spinDegPerS(), 20.0);
  EXPECT_DOUBLE_EQ(settings_.spinFHz(), 0.8);
  // The session folder appears with the first rows.
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return controller_.run() != nullptr && !controller_.run()->sessionDir.empty(); },
      10000));
  EXPECT_TRUE(controller_.run()->sessionDir.string().starts_with(
      dir_.filePath(QStringLiteral("sessions")).toStdString()));
}

TEST_F(RunLauncherTest, TheExactInverseChosenInThePanelReachesTheRun) {
  spin_.setParams(parameters_.params());
  spin_.setTarget(20.0, 0.8);
  spin_.setExactInverse(true);
  connectSimulated();
  launcher_.setLinearMap(kMap);
  QSignalSpy failed(&launcher_, &RunLauncher::startFailed);
  launcher_.request(RunMode::kSpin);
  const bool running = started();
  const QString error = failed.isEmpty() ? QString() : failed.at(0).at(0).toString();
  ASSERT_TRUE(running) << error.toStdString();
  EXPECT_EQ(runningPlan().inverse, device::InverseKind::kExact);
}

TEST_F(RunLauncherTest, AnOrbitRequestRunsTheOrbitPanelsOrbitAndManualRunsNothing) {
  connectSimulated();
  launcher_.setLinearMap(kMap);
  launcher_.request(RunMode::kManual);
  EXPECT_FALSE(launcher_.pending());
  EXPECT_FALSE(controller_.isRunning());
  launcher_.request(RunMode::kOrbit);
  ASSERT_TRUE(started());
  EXPECT_FALSE(launcher_.runningSpin());
  EXPECT_EQ(runningPlan().kind, device::PlanKind::kOrbit);
  EXPECT_EQ(runningPlan().orbit.type, orbit_.orbit().type);
  EXPECT_DOUBLE_EQ(runningPlan().fHz, orbit_.orbit().fHz);
  EXPECT_EQ(settings_.orbit().type, orbit_.orbit().type);
}

TEST_F(RunLauncherTest, ADemoSpinBeyondTheTravelRunsAtTheLowestFittingF) {
  spin_.setTarget(30.0, 0.3);  // slow f: a large circle, P beyond the travel
  ASSERT_FALSE(spin_.plan().fits);
  ASSERT_GT(spin_.plan().fMinHz, 0.3);
  connectSimulated();
  launcher_.setLinearMap(kMap);
  launcher_.request(RunMode::kSpin, /*demo=*/true);
  ASSERT_TRUE(started());
  EXPECT_TRUE(spin_.plan().fits);
  EXPECT_GE(runningPlan().fHz, spin_.plan().fMinHz - 1e-9);
  EXPECT_LT(runningPlan().fHz, spin_.plan().fMinHz + 0.02);  // the spin box's resolution

  // Not a demo: the same request is refused by the travel check instead.
  controller_.stopRun();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !controller_.isRunning(); }, 10000));
  spin_.setTarget(30.0, 0.3);
  QSignalSpy failed(&launcher_, &RunLauncher::startFailed);
  launcher_.request(RunMode::kSpin);
  EXPECT_FALSE(started());
  EXPECT_FALSE(controller_.isRunning());
  ASSERT_EQ(failed.count(), 1);
  const QString why = failed.at(0).at(0).toString();
  // Worded by the GUI from the plan's data (translatable), not the run control's English.
  EXPECT_TRUE(why.startsWith(QStringLiteral("P = "))) << why.toStdString();
  EXPECT_FALSE(why.contains(QStringLiteral("the spin of"))) << why.toStdString();
}

// A new user's --demo spin: the panel's default plan (10 deg/s at 0.5 Hz) fits, so it runs as it
// is, at its own f.
TEST_F(RunLauncherTest, ADemoSpinWithTheDefaultsRunsThemUnchanged) {
  ASSERT_TRUE(spin_.plan().fits);
  connectSimulated();
  launcher_.setLinearMap(kMap);
  launcher_.request(RunMode::kSpin, /*demo=*/true);
  ASSERT_TRUE(started());
  EXPECT_DOUBLE_EQ(runningPlan().spinDegPerS, 10.0);
  EXPECT_DOUBLE_EQ(runningPlan().fHz, 0.5);
  EXPECT_DOUBLE_EQ(settings_.spinFHz(), 0.5);
}

}  // namespace
}  // namespace ballcloth::gui
