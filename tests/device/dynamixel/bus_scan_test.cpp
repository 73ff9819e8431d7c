// The bus scan against the emulated servo bus of ballcloth-sim on an in-memory line, behind the
// fault injector for the garbled collision and the late replies (these on a clock the test owns).
#include "device/dynamixel/bus_scan.h"

#include <gtest/gtest.h>

#include "tests/support/emulated_servo_bus.h"
#include "tests/support/fake_transport.h"
#include "tests/support/fault_injecting_transport.h"
#include "tests/support/manual_clock.h"

namespace ballcloth::device::dxl {
namespace {

// A short wait per baud: the emulated servos answer at once and the tests use low IDs.
ScanOptions quick(std::vector<int> bauds) {
  ScanOptions o;
  o.bauds = std::move(bauds);
  o.maxId = 10;
  return o;
}

TEST(BusScan, FindsServosAtTheirBaudWhateverBaudThePortStartsAt) {
  EmulatedServoBus bus({3, 1}, {}, 1000000);
  FakeTransport port;
  bus.attach(port);
  const ScanResult r = scanBus(port, quick({57600, 1000000, 115200}));
  ASSERT_TRUE(r.failure.ok()) << r.failure.message;
  EXPECT_EQ(r.baudsTried, (std::vector<int>{57600, 1000000, 115200}));
  ASSERT_EQ(r.servos.size(), 2u);
  EXPECT_EQ(r.servos[0].id, 1);
  EXPECT_EQ(r.servos[1].id, 3);
  for (const ScannedServo& s : r.servos) {
    EXPECT_EQ(s.baud, 1000000);
    EXPECT_EQ(s.modelNumber, kXm430W210ModelNumber);
    EXPECT_EQ(s.model, "XM430-W210");
    EXPECT_EQ(s.firmware, 38);
  }
  EXPECT_TRUE(r.collisions.empty());
  EXPECT_EQ(port.baud(), 115200) << "left at the last baud tried";
}

TEST(BusScan, OneBroadcastPingPerBaud) {
  EmulatedServoBus bus({1, 2});
  FakeTransport port;
  bus.attach(port);
  const ScanResult r = scanBus(port, quick({57600, 9600}));
  EXPECT_EQ(r.servos.size(), 2u);
  PacketParser parser(PacketParser::Direction::kInstruction);
  const auto sent = parser.feed(port.written());
  ASSERT_EQ(sent.size(), 2u);
  for (const ParseResult& p : sent) {
    EXPECT_EQ(p.packet.id, kBroadcastId);
    EXPECT_EQ(p.packet.instruction, instruction::kPing);
  }
}

TEST(BusScan, ReportsWhenNothingAnswersAtAnyBaud) {
  EmulatedServoBus bus({1, 2}, {}, 4500000);  // a rate the default list does not try
  FakeTransport port;
  bus.attach(port);
  ScanOptions o;
  o.maxId = 10;
  const ScanResult r = scanBus(port, o);
  EXPECT_TRUE(r.failure.ok());
  EXPECT_TRUE(r.servos.empty());
  EXPECT_EQ(r.baudsTried, (std::vector<int>{57600, 1000000, 115200, 2000000, 3000000, 4000000, 9600}));
  EXPECT_TRUE(r.collisions.empty());
}

TEST(BusScan, TwoStatusPacketsForOneIdAreACollision) {
  EmulatedServoBus bus({1, 1, 2});
  FakeTransport port;
  bus.attach(port);
  const ScanResult r = scanBus(port, quick({57600}));
  ASSERT_EQ(r.collisions.size(), 1u);
  EXPECT_EQ(r.collisions[0].id, 1);
  EXPECT_EQ(r.collisions[0].baud, 57600);
  EXPECT_NE(r.collisions[0].evidence.find("2 status packets for ID 1"), std::string::npos);
  ASSERT_EQ(r.servos.size(), 2u) << "each ID listed once";
}

TEST(BusScan, GarbledBytesAfterTheBroadcastPingAreACollision) {
  EmulatedServoBus bus({1, 2});
  auto fake = std::make_unique<FakeTransport>();
  bus.attach(*fake);
  FaultInjectingTransport port(std::move(fake));
  port.scheduleReplies({FaultInjectingTransport::PacketFault::kPass,
                        FaultInjectingTransport::PacketFault::kCorrupt});
  const ScanResult r = scanBus(port, quick({57600}));
  ASSERT_EQ(r.collisions.size(), 1u);
  EXPECT_EQ(r.collisions[0].id, 2) << "the damaged packet's header names ID 2";
  EXPECT_NE(r.collisions[0].evidence.find("garbled"), std::string::npos);
  ASSERT_EQ(r.servos.size(), 1u);
  EXPECT_EQ(r.servos[0].id, 1);
}

TEST(BusScan, TheWaitIsTheVendorSdksForTheHighestId) {
  // 14 bytes x 253 IDs at 57600 baud + 3 ms x 253 + 16 ms.
  EXPECT_EQ(broadcastPingWait(57600, 252).count(), 1390);
  EXPECT_EQ(broadcastPingWait(1000000, 10).count(), 51);
}

TEST(BusScan, StopsWhenCancelled) {
  EmulatedServoBus bus({1});
  FakeTransport port;
  bus.attach(port);
  int asked = 0;
  const ScanResult r = scanBus(port, quick({57600, 1000000}), [&] { return ++asked > 1; });
  EXPECT_TRUE(r.cancelled);
  EXPECT_EQ(r.baudsTried, (std::vector<int>{57600}));
}

// The bus of servos 1 and 2 behind a fault injector, all on a clock that jumps to each deadline, so
// "late" means late by the scan's own time, whatever the machine's load.
struct LateBench {
  std::shared_ptr<ManualClock> clock = std::make_shared<ManualClock>();
  EmulatedServoBus bus{{1, 2}};
  FaultInjectingTransport port{attached(), clock};

  LateBench() { clock->autoAdvance(true); }
  std::unique_ptr<FakeTransport> attached() {
    auto fake = std::make_unique<FakeTransport>("fake", clock);
    bus.attach(*fake);
    return fake;
  }
  ScanOptions options(std::vector<int> bauds) {
    ScanOptions o = quick(std::move(bauds));
    o.clock = clock;
    return o;
  }
  // Servo 2's answer to the first PING comes `late` after it.
  void delaySecondAnswer(std::chrono::milliseconds late) {
    port.setDelay(late);
    port.scheduleReplies({FaultInjectingTransport::PacketFault::kPass,
                          FaultInjectingTransport::PacketFault::kDelay});
  }
};

// Servo 2 answers after the window and its grace (a starved emulator): the first PING finds servo
// 1 only; with 1 and 2 expected, 57600 is pinged again with a window of twice the first plus the
// slack, which finds servo 2. Its late first answer meets the retry's and is not a collision.
TEST(BusScan, AnExpectedServoThatAnswersLateIsFoundByARetry) {
  LateBench b;
  const auto window = broadcastPingWait(57600, 10);
  b.delaySecondAnswer(window + kLateReplyGrace + std::chrono::milliseconds(200));
  ScanOptions o = b.options({57600});
  o.expectedIds = {1, 2};
  const ScanResult r = scanBus(b.port, o);
  ASSERT_EQ(r.servos.size(), 2u);
  EXPECT_EQ(r.servos[1].id, 2);
  EXPECT_EQ(r.servos[1].baud, 57600);
  EXPECT_TRUE(r.collisions.empty()) << r.collisions[0].evidence;
  ASSERT_EQ(r.retries.size(), 1u);
  EXPECT_EQ(r.retries[0].baud, 57600);
  EXPECT_EQ(r.retries[0].reason, ScanRetryReason::kExpectedIds);
  EXPECT_EQ(r.retries[0].window, 2 * window + kRetrySlack);
  EXPECT_EQ(r.retries[0].foundIds, (std::vector<std::uint8_t>{2}));
  EXPECT_TRUE(r.missingIds.empty());
  const double expectedS =
      std::chrono::duration<double>(window + r.retries[0].window + 2 * kLateReplyGrace).count();
  EXPECT_NEAR(r.elapsedS, expectedS, 0.005);

  // Without expectations nothing says that a servo is missing: the scan reports what answered.
  LateBench plain;
  plain.delaySecondAnswer(window + kLateReplyGrace + std::chrono::milliseconds(200));
  const ScanResult one = scanBus(plain.port, plain.options({57600}));
  EXPECT_EQ(one.servos.size(), 1u);
  EXPECT_TRUE(one.retries.empty());
}

// An answer that comes in the grace after the window is a late reply: it counts, and the baud is
// pinged again (in case more come later still), even with no IDs expected.
TEST(BusScan, ALateReplyBringsARetryAtItsBaud) {
  LateBench b;
  const auto window = broadcastPingWait(57600, 10);
  b.delaySecondAnswer(window + kLateReplyGrace / 2);
  const ScanResult r = scanBus(b.port, b.options({57600, 1000000}));
  ASSERT_EQ(r.servos.size(), 2u);
  EXPECT_EQ(r.servos[1].baud, 57600);
  ASSERT_EQ(r.retries.size(), 1u);
  EXPECT_EQ(r.retries[0].baud, 57600);
  EXPECT_EQ(r.retries[0].reason, ScanRetryReason::kLateReply);
  EXPECT_TRUE(r.retries[0].foundIds.empty());
  EXPECT_TRUE(r.collisions.empty());
}

// An expected ID that never answers: the baud where the servos answered again, each retry's window
// twice the last plus the slack, up to `retries` rounds; then it is named missing. When nothing
// answered at all, every baud is pinged again.
TEST(BusScan, AnExpectedIdThatNeverAnswersIsNamedAfterTheRetries) {
  LateBench b;
  ScanOptions o = b.options({1000000, 57600});
  o.expectedIds = {1, 2, 5};
  const ScanResult r = scanBus(b.port, o);
  EXPECT_EQ(r.servos.size(), 2u);
  EXPECT_EQ(r.missingIds, (std::vector<int>{5}));
  ASSERT_EQ(r.retries.size(), 2u);
  const auto window = broadcastPingWait(57600, 10);
  EXPECT_EQ(r.retries[0].baud, 57600);
  EXPECT_EQ(r.retries[0].window, 2 * window + kRetrySlack);
  EXPECT_EQ(r.retries[1].baud, 57600);
  EXPECT_EQ(r.retries[1].window, 2 * r.retries[0].window + kRetrySlack);
  for (const ScanRetry& retry : r.retries) {
    EXPECT_EQ(retry.reason, ScanRetryReason::kExpectedIds);
    EXPECT_TRUE(retry.foundIds.empty());
  }
  EXPECT_EQ(r.baudsTried, (std::vector<int>{1000000, 57600})) << "the first pass's";

  LateBench silent;
  silent.port.setSilent(true);
  ScanOptions all = silent.options({1000000, 57600});
  all.expectedIds = {1};
  all.retries = 1;
  const ScanResult nothing = scanBus(silent.port, all);
  ASSERT_EQ(nothing.retries.size(), 2u);
  EXPECT_EQ(nothing.retries[0].baud, 1000000);
  EXPECT_EQ(nothing.retries[1].baud, 57600);
  EXPECT_EQ(nothing.missingIds, (std::vector<int>{1}));

  LateBench none;
  ScanOptions no = none.options({57600});
  no.expectedIds = {5};
  no.retries = 0;
  const ScanResult n = scanBus(none.port, no);
  EXPECT_TRUE(n.retries.empty());
  EXPECT_EQ(n.missingIds, (std::vector<int>{5}));
}

}  // namespace
}  // namespace ballcloth::device::dxl
