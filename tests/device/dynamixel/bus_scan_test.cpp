// The bus scan against the emulated servo bus of ballcloth-sim on an in-memory line, behind the
// fault injector for the garbled collision.
#include "device/dynamixel/bus_scan.h"

#include <gtest/gtest.h>

#include "tests/support/emulated_servo_bus.h"
#include "tests/support/fault_injecting_transport.h"
#include "tests/support/fake_transport.h"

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

}  // namespace
}  // namespace ballcloth::device::dxl
