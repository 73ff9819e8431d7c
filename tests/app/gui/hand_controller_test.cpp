// The hand controller on the simulated hand: the newest connect request wins, a new geometry
// remakes a simulated hand (only) from its own options, requests return at once and their answers
// follow in order, and the emergency stop shows as under way until the hand confirms it.
#include "app/gui/hand_controller.h"

#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QTest>
#include <optional>
#include <string>
#include <vector>

namespace ballcloth::gui {
namespace {

constexpr int kConnectTimeoutMs = 20000;

device::HandOptions simulated(double a) {
  device::HandOptions o;
  o.kind = device::HandKind::kSimulated;
  o.params.a = a;
  return o;
}

// Two connects in a row: the first is dropped unseen (its hand disconnected as it is destroyed),
// the second is the hand the controller ends up with, announced once.
TEST(HandController, TheNewestConnectRequestWins) {
  HandController controller;
  QSignalSpy connected(&controller, &HandController::connected);
  controller.connectHand(simulated(80.0));
  controller.connectHand(simulated(90.0));
  EXPECT_TRUE(controller.isConnecting());
  ASSERT_TRUE(QTest::qWaitFor([&] { return controller.isConnected(); }, kConnectTimeoutMs));
  EXPECT_FALSE(controller.isConnecting());
  EXPECT_EQ(controller.handOptions().params.a, 90.0);
  QCoreApplication::processEvents();
  EXPECT_EQ(connected.count(), 1);
  EXPECT_EQ(controller.playback(), nullptr) << "a live hand has no timeline";

  // A disconnect while connecting drops that connect too: the next connect waits for it, and only
  // the next one is announced.
  controller.connectHand(simulated(85.0));
  controller.disconnectHand();
  EXPECT_FALSE(controller.isConnecting());
  EXPECT_FALSE(controller.isConnected());
  controller.connectHand(simulated(70.0));
  ASSERT_TRUE(QTest::qWaitFor([&] { return controller.isConnected(); }, kConnectTimeoutMs));
  QCoreApplication::processEvents();
  EXPECT_EQ(controller.handOptions().params.a, 70.0);
  EXPECT_EQ(connected.count(), 2);
  controller.disconnectHand();
}

TEST(HandController, ANewGeometryRemakesOnlyASimulatedHand) {
  HandController controller;
  model::Params p;
  p.a = 90.0;
  EXPECT_FALSE(controller.remakeForGeometry(p)) << "no hand to remake";
  controller.connectHand(simulated(75.0));
  ASSERT_TRUE(QTest::qWaitFor([&] { return controller.isConnected(); }, kConnectTimeoutMs));
  ASSERT_TRUE(controller.remakeForGeometry(p));
  ASSERT_TRUE(QTest::qWaitFor([&] { return controller.isConnected(); }, kConnectTimeoutMs));
  EXPECT_EQ(controller.handOptions().params.a, 90.0);
  EXPECT_EQ(controller.handOptions().kind, device::HandKind::kSimulated);
  controller.disconnectHand();
}

// Requests return at once; the device thread's answers follow, in the order they happened.
TEST(HandController, RequestsReturnAtOnceAndTheirAnswersFollowInOrder) {
  HandController controller;
  controller.connectHand(simulated(75.0));
  ASSERT_TRUE(QTest::qWaitFor([&] { return controller.isConnected(); }, kConnectTimeoutMs));
  std::vector<std::string> heard;
  QObject::connect(&controller, &HandController::runStarted, [&] { heard.push_back("started"); });
  QObject::connect(&controller, &HandController::runEnded, [&] { heard.push_back("ended"); });
  QObject::connect(&controller, &HandController::disconnected,
                   [&] { heard.push_back("disconnected"); });
  device::RunOptions run;
  run.durationS = 600.0;
  EXPECT_TRUE(controller.startRun(run).isEmpty());
  EXPECT_EQ(controller.runPhase(), HandController::RunPhase::kStarting);
  EXPECT_EQ(controller.startRun(run), QStringLiteral("A run is already going."));
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return controller.runPhase() == HandController::RunPhase::kRunning; }, 20000));
  ASSERT_NE(controller.run(), nullptr);
  EXPECT_TRUE(controller.run()->plan.ok);
  controller.stopRun();
  EXPECT_EQ(controller.runPhase(), HandController::RunPhase::kStopping);
  controller.disconnectHand();
  EXPECT_FALSE(controller.isConnected()) << "nothing more is asked of the hand";
  EXPECT_TRUE(controller.isDisconnecting());
  ASSERT_TRUE(QTest::qWaitFor([&] { return !controller.isDisconnecting(); }, 20000));
  EXPECT_EQ(heard, (std::vector<std::string>{"started", "ended", "disconnected"}));
  EXPECT_FALSE(controller.isRunning());
  ASSERT_NE(controller.run(), nullptr);
  EXPECT_TRUE(controller.run()->summary.has_value()) << "the last run keeps its figures";
}

// The emergency stop is under way until the hand says the torque is off; with no hand to stop,
// the lane answers that at once.
TEST(HandController, AnEmergencyStopIsUnderWayUntilTheHandConfirmsIt) {
  HandController controller;
  controller.emergencyStop();
  EXPECT_TRUE(controller.stopPending());
  ASSERT_TRUE(QTest::qWaitFor([&] { return !controller.stopPending(); }, 5000));
  controller.connectHand(simulated(75.0));
  ASSERT_TRUE(QTest::qWaitFor([&] { return controller.status().torqueOn; }, kConnectTimeoutMs));
  controller.emergencyStop();
  EXPECT_TRUE(controller.stopPending());
  ASSERT_TRUE(QTest::qWaitFor([&] { return !controller.stopPending(); }, 5000));
  EXPECT_TRUE(controller.status().emergencyStopped);
  EXPECT_FALSE(controller.status().torqueOn);
  EXPECT_FALSE(controller.hand()->status().torqueOn);
  controller.clearEmergencyStop();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !controller.status().emergencyStopped; }, 5000));
  controller.setTorque(true);
  EXPECT_EQ(controller.torquePending(), std::optional<bool>(true));
  ASSERT_TRUE(QTest::qWaitFor([&] { return !controller.torquePending(); }, 5000));
  ASSERT_TRUE(QTest::qWaitFor([&] { return controller.status().torqueOn; }, 5000));
  controller.disconnectHand();
}

}  // namespace
}  // namespace ballcloth::gui
