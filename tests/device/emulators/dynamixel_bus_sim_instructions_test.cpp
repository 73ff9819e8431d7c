// The instructions of a bench's set-up tools and the vendor's SDK on the emulated bus: BULK READ /
// WRITE, REG WRITE + ACTION, FACTORY RESET, ID and baud changes, Return Delay Time, broadcast PING
// order and two servos on one ID (ROBOTIS Protocol 2.0 e-Manual).
#include <gtest/gtest.h>

#include "device/dynamixel/packet.h"
#include "device/dynamixel/packet_parser.h"
#include "tests/device/emulators/bus_sim_support.h"
#include "device/emulators/dynamixel_bus_sim.h"

namespace ballcloth::device {
namespace {

using dxl::Bytes;
namespace inst = dxl::instruction;
namespace reg = dxl::reg;

using testing::le;
using testing::statuses;

std::vector<dxl::Packet> send(DynamixelBusSim& bus, std::uint8_t id, std::uint8_t instruction,
                              const Bytes& params) {
  return statuses(bus.feed(dxl::buildInstruction(id, instruction, params)));
}

void write(DynamixelBusSim& bus, std::uint8_t id, dxl::Register r, std::uint32_t value) {
  const auto s = statuses(bus.feed(dxl::writePacket(id, r.address, le(value, r.size))));
  ASSERT_EQ(s.size(), 1u);
  ASSERT_EQ(s[0].error, 0);
}

std::uint32_t read(DynamixelBusSim& bus, std::uint8_t id, dxl::Register r) {
  const auto s = statuses(bus.feed(dxl::readPacket(id, r.address, r.size)));
  EXPECT_EQ(s.size(), 1u);
  return s.size() == 1 ? dxl::readLe(s[0].params) : ~0u;
}

std::vector<std::uint8_t> pingIds(DynamixelBusSim& bus) {
  std::vector<std::uint8_t> ids;
  for (const auto& p : send(bus, dxl::kBroadcastId, inst::kPing, {})) ids.push_back(p.id);
  return ids;
}

TEST(DynamixelBusSimInstructions, BulkReadAnswersEachServoWithItsOwnRange) {
  const std::uint8_t ids[] = {1, 2};
  DynamixelBusSim bus(ids);
  write(bus, 2, reg::kReturnDelayTime, 7);
  // Servo 2: Return Delay Time (9, 1 byte); servo 1: Model Number (0, 2 bytes).
  const Bytes params{2, 9, 0, 1, 0, 1, 0, 0, 2, 0};
  const auto s = send(bus, dxl::kBroadcastId, inst::kBulkRead, params);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].id, 2);
  EXPECT_EQ(s[0].params, Bytes{7});
  EXPECT_EQ(s[1].id, 1);
  EXPECT_EQ(dxl::readLe(s[1].params), dxl::kXm430W210ModelNumber);
  // A missing servo ends the chain; a malformed list is ignored.
  EXPECT_EQ(send(bus, dxl::kBroadcastId, inst::kBulkRead, Bytes{9, 0, 0, 2, 0, 1, 0, 0, 2, 0})
                .size(),
            0u);
  EXPECT_TRUE(send(bus, dxl::kBroadcastId, inst::kBulkRead, Bytes{1, 0, 0, 2}).empty());
}

TEST(DynamixelBusSimInstructions, BulkWriteWritesEachServosOwnRegisterWithoutReply) {
  const std::uint8_t ids[] = {1, 2};
  DynamixelBusSim bus(ids);
  // Servo 1: LED (65) = 1; servo 2: Profile Velocity (112, 4 bytes) = 300.
  Bytes params{1, 65, 0, 1, 0, 1, 2, 112, 0, 4, 0};
  const Bytes v = le(300, 4);
  params.insert(params.end(), v.begin(), v.end());
  EXPECT_TRUE(bus.feed(dxl::buildInstruction(dxl::kBroadcastId, inst::kBulkWrite, params)).empty());
  EXPECT_EQ(read(bus, 1, {65, 1}), 1u);
  EXPECT_EQ(read(bus, 2, {65, 1}), 0u);
  EXPECT_EQ(read(bus, 2, reg::kProfileVelocity), 300u);
  // A truncated entry makes every servo ignore the whole packet.
  EXPECT_TRUE(bus.feed(dxl::buildInstruction(dxl::kBroadcastId, inst::kBulkWrite,
                                             Bytes{1, 65, 0, 1, 0, 0, 2, 65, 0, 1, 0}))
                  .empty());
  EXPECT_EQ(read(bus, 1, {65, 1}), 1u) << "servo 1's share was not carried out";
}

TEST(DynamixelBusSimInstructions, RegWriteWaitsForAction) {
  const std::uint8_t ids[] = {1, 2};
  DynamixelBusSim bus(ids);
  for (std::uint8_t id : ids) {
    const auto s = send(bus, id, inst::kRegWrite, Bytes{65, 0, 1});  // LED on, later
    ASSERT_EQ(s.size(), 1u);
    EXPECT_EQ(s[0].error, 0);
  }
  EXPECT_EQ(read(bus, 1, {65, 1}), 0u) << "not before ACTION";
  EXPECT_EQ(read(bus, 1, {69, 1}), 1u) << "Registered Instruction";
  EXPECT_TRUE(send(bus, dxl::kBroadcastId, inst::kAction, {}).empty());
  EXPECT_EQ(read(bus, 1, {65, 1}), 1u);
  EXPECT_EQ(read(bus, 2, {65, 1}), 1u);
  EXPECT_EQ(read(bus, 1, {69, 1}), 0u);
  // A REG WRITE the servo could never carry out is refused at once.
  const auto refused = send(bus, 1, inst::kRegWrite, Bytes{0, 0, 1, 0});  // Model Number
  ASSERT_EQ(refused.size(), 1u);
  EXPECT_EQ(refused[0].error, static_cast<std::uint8_t>(dxl::StatusErrorCode::kAccess));
}

TEST(DynamixelBusSimInstructions, FactoryResetKeepsWhatItsOptionSays) {
  const std::uint8_t ids[] = {4};
  DynamixelBusSim bus(ids);
  write(bus, 4, reg::kReturnDelayTime, 0);
  write(bus, 4, reg::kMaxPositionLimit, 3000);
  // 0x02: all but ID and baud.
  ASSERT_EQ(send(bus, 4, inst::kFactoryReset, Bytes{0x02}).size(), 1u);
  EXPECT_EQ(read(bus, 4, reg::kReturnDelayTime), 250u);
  EXPECT_EQ(read(bus, 4, reg::kMaxPositionLimit), 4095u);
  // 0x01: all but the ID, so the baud goes back to 57600.
  write(bus, 4, reg::kBaudRate, dxl::baud_code::k1M);
  bus.setHostBaud(1000000);
  const auto reset1 = send(bus, 4, inst::kFactoryReset, Bytes{0x01});
  ASSERT_EQ(reset1.size(), 1u) << "answered at the old baud";
  EXPECT_TRUE(pingIds(bus).empty());
  bus.setHostBaud(57600);
  EXPECT_EQ(pingIds(bus), (std::vector<std::uint8_t>{4}));
  // A broadcast 0xFF is not carried out; a unicast one gives ID 1, its status still from ID 4.
  EXPECT_TRUE(send(bus, dxl::kBroadcastId, inst::kFactoryReset, Bytes{0xFF}).empty());
  EXPECT_EQ(pingIds(bus), (std::vector<std::uint8_t>{4}));
  const auto resetAll = send(bus, 4, inst::kFactoryReset, Bytes{0xFF});
  ASSERT_EQ(resetAll.size(), 1u);
  EXPECT_EQ(resetAll[0].id, 4);
  EXPECT_EQ(pingIds(bus), (std::vector<std::uint8_t>{1}));
  // Unknown options are refused.
  const auto bad = send(bus, 1, inst::kFactoryReset, Bytes{0x03});
  ASSERT_EQ(bad.size(), 1u);
  EXPECT_EQ(bad[0].error, static_cast<std::uint8_t>(dxl::StatusErrorCode::kDataRange));
}

TEST(DynamixelBusSimInstructions, AnIdChangeAnswersFromTheOldIdThenAtTheNew) {
  const std::uint8_t ids[] = {1, 2};
  DynamixelBusSim bus(ids);
  const auto s = statuses(bus.feed(dxl::writePacket(1, reg::kId.address, Bytes{7})));
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].id, 1);
  EXPECT_EQ(pingIds(bus), (std::vector<std::uint8_t>{2, 7})) << "broadcast PING in ID order";
  EXPECT_EQ(read(bus, 7, reg::kId), 7u);
  EXPECT_TRUE(send(bus, 1, inst::kPing, {}).empty());
}

TEST(DynamixelBusSimInstructions, ABaudChangeTakesEffectAfterItsStatus) {
  const std::uint8_t ids[] = {1, 2};
  DynamixelBusSim bus(ids);
  const auto s =
      statuses(bus.feed(dxl::writePacket(2, reg::kBaudRate.address, Bytes{dxl::baud_code::k1M})));
  ASSERT_EQ(s.size(), 1u) << "the status still leaves at 57600";
  EXPECT_EQ(pingIds(bus), (std::vector<std::uint8_t>{1}));
  bus.setHostBaud(1000000);
  EXPECT_EQ(pingIds(bus), (std::vector<std::uint8_t>{2}));
  bus.setHostBaud(9600);
  EXPECT_TRUE(pingIds(bus).empty());
  EXPECT_GT(bus.stats().unheard, 0u);
}

TEST(DynamixelBusSimInstructions, StatusesLeaveAfterTheReturnDelayAndEachOther) {
  const std::uint8_t ids[] = {1, 2};
  DynamixelBusSim bus(ids);
  auto timed = bus.feedTimed(dxl::pingPacket(1));
  ASSERT_EQ(timed.size(), 1u);
  EXPECT_DOUBLE_EQ(timed[0].delayS, 500e-6) << "factory Return Delay Time 250 x 2 us";
  write(bus, 1, reg::kReturnDelayTime, 0);
  write(bus, 2, reg::kReturnDelayTime, 0);
  timed = bus.feedTimed(dxl::pingPacket(dxl::kBroadcastId));
  ASSERT_EQ(timed.size(), 2u);
  EXPECT_DOUBLE_EQ(timed[0].delayS, 0.0);
  // The second waits for the first's 14 bytes at 57600 baud, 10 bits each.
  EXPECT_NEAR(timed[1].delayS, 14 * 10.0 / 57600.0, 1e-9);
}

TEST(DynamixelBusSimInstructions, TwoServosOnOneIdBothAnswer) {
  const std::uint8_t ids[] = {1, 1, 2};
  DynamixelBusSim bus(ids);
  EXPECT_EQ(pingIds(bus), (std::vector<std::uint8_t>{1, 1, 2}));
  EXPECT_EQ(send(bus, 1, inst::kPing, {}).size(), 2u);
}

TEST(DynamixelBusSimInstructions, RefusesABaudTheXSeriesLacks) {
  const std::uint8_t ids[] = {1};
  EXPECT_THROW(DynamixelBusSim(ids, 2048, 12345), std::invalid_argument);
}

}  // namespace
}  // namespace ballcloth::device
