// The hand controller on the simulated hand: the newest connect request wins, and a new geometry
// remakes a simulated hand (only) from its own options.
#include "app/gui/hand_controller.h"

#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QTest>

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

}  // namespace
}  // namespace ballcloth::gui
