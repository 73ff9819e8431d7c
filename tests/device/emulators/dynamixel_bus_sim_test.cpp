// The emulated servo bus against the known-answer vectors of docs/hardware.md 3.8 (from ROBOTIS'
// Protocol 2.0 documentation) and the control-table rules of the X-series e-Manual. Motion is
// checked against the closed form of a trapezoidal profile.
#include "device/emulators/dynamixel_bus_sim.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "device/dynamixel/packet.h"
#include "device/dynamixel/packet_parser.h"
#include "tests/device/emulators/bus_sim_support.h"

namespace ballcloth::device {
namespace {

using dxl::Bytes;
namespace reg = dxl::reg;

constexpr std::array<std::uint8_t, 2> kIds{1, 2};

using testing::le;
using testing::statuses;

std::uint8_t errorOf(DynamixelBusSim& bus, const Bytes& packet) {
  const auto s = statuses(bus.feed(packet));
  EXPECT_EQ(s.size(), 1u);
  return s.empty() ? 0xFF : s[0].error;
}

std::uint8_t writeError(DynamixelBusSim& bus, std::uint8_t id, std::uint16_t address,
                        std::uint32_t value, std::size_t size) {
  return errorOf(bus, dxl::writePacket(id, address, le(value, size)));
}

// The value a READ returns, or ~0u when the servo did not answer once.
std::uint32_t readValue(DynamixelBusSim& bus, std::uint8_t id, std::uint16_t address, std::uint16_t size) {
  const auto r = statuses(bus.feed(dxl::readPacket(id, address, size)));
  EXPECT_EQ(r.size(), 1u);
  return r.size() == 1 ? dxl::readLe(r[0].params) : ~0u;
}

std::uint8_t code(dxl::StatusErrorCode c) { return static_cast<std::uint8_t>(c); }

TEST(DynamixelBusSim, AnswersTheKnownAnswerVectors) {
  DynamixelBusSim bus(kIds, 166);
  EXPECT_EQ(bus.feed(Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x03, 0x00, 0x01, 0x19, 0x4E}),
            (Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x07, 0x00, 0x55, 0x00, 0x06, 0x04, 0x26, 0x65, 0x5D}));
  EXPECT_EQ(bus.feed(Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x07, 0x00, 0x02, 0x84, 0x00, 0x04, 0x00,
                           0x1D, 0x15}),
            (Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x08, 0x00, 0x55, 0x00, 0xA6, 0x00, 0x00, 0x00,
                   0x8C, 0xC0}));
  EXPECT_EQ(bus.feed(Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x09, 0x00, 0x03, 0x74, 0x00, 0x00, 0x02,
                           0x00, 0x00, 0xCA, 0x89}),
            (Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x04, 0x00, 0x55, 0x00, 0xA1, 0x0C}));
  EXPECT_EQ(bus.servo(1)->goalPositionTicks(), 512);

  EXPECT_TRUE(bus.feed(Bytes{0xFF, 0xFF, 0xFD, 0x00, 0xFE, 0x11, 0x00, 0x83, 0x74, 0x00, 0x04,
                             0x00, 0x01, 0x96, 0x00, 0x00, 0x00, 0x02, 0xAA, 0x00, 0x00, 0x00,
                             0x82, 0x87})
                  .empty());
  EXPECT_EQ(bus.servo(1)->goalPositionTicks(), 150);
  EXPECT_EQ(bus.servo(2)->goalPositionTicks(), 170);

  const auto replies = statuses(bus.feed(Bytes{0xFF, 0xFF, 0xFD, 0x00, 0xFE, 0x09, 0x00, 0x82, 0x84,
                                               0x00, 0x04, 0x00, 0x01, 0x02, 0xCE, 0xFA}));
  ASSERT_EQ(replies.size(), 2u);
  EXPECT_EQ(replies[0].id, 1);
  EXPECT_EQ(replies[1].id, 2);
  EXPECT_EQ(dxl::readLe(replies[0].params), 166u);
  EXPECT_EQ(dxl::readLe(replies[1].params), 166u);
}

TEST(DynamixelBusSim, SyncReadRepliesInTheListedOrderAndStopsAtAMissingServo) {
  DynamixelBusSim bus(kIds);
  const std::array<std::uint8_t, 2> reversed{2, 1};
  auto r = statuses(bus.feed(dxl::syncReadPacket(reg::kPresentPosition.address, 4, reversed)));
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].id, 2);
  EXPECT_EQ(r[1].id, 1);
  const std::array<std::uint8_t, 3> withMissing{1, 7, 2};
  r = statuses(bus.feed(dxl::syncReadPacket(reg::kPresentPosition.address, 4, withMissing)));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].id, 1);
}

TEST(DynamixelBusSim, BroadcastRules) {
  DynamixelBusSim bus(kIds);
  EXPECT_TRUE(bus.feed(dxl::readPacket(dxl::kBroadcastId, reg::kPresentPosition.address, 4)).empty());
  EXPECT_TRUE(bus.feed(dxl::writePacket(dxl::kBroadcastId, reg::kGoalPosition.address, le(1000, 4)))
                  .empty());
  EXPECT_EQ(bus.servo(1)->goalPositionTicks(), 1000);
  EXPECT_EQ(bus.servo(2)->goalPositionTicks(), 1000);
  const auto pings = statuses(bus.feed(dxl::pingPacket(dxl::kBroadcastId)));
  ASSERT_EQ(pings.size(), 2u);
  EXPECT_EQ(pings[0].id, 1);
  EXPECT_EQ(pings[1].id, 2);
  // Nobody has ID 9: silence, as on a real bus.
  EXPECT_TRUE(bus.feed(dxl::pingPacket(9)).empty());
  // SYNC instructions are broadcast-only.
  EXPECT_EQ(errorOf(bus, dxl::buildInstruction(1, dxl::instruction::kSyncRead,
                                               Bytes{0x84, 0x00, 0x04, 0x00, 0x01})),
            code(dxl::StatusErrorCode::kInstruction));
}

TEST(DynamixelBusSim, EepromIsWritableOnlyWithTorqueOff) {
  DynamixelBusSim bus(kIds);
  const auto limit = dxl::writePacket(1, reg::kMaxPositionLimit.address, le(3000, 4));
  EXPECT_EQ(errorOf(bus, limit), 0);
  EXPECT_EQ(writeError(bus, 1, reg::kTorqueEnable.address, 1, 1), 0);
  EXPECT_TRUE(bus.servo(1)->torqueOn());
  EXPECT_EQ(writeError(bus, 1, reg::kMaxPositionLimit.address, 4000, 4),
            code(dxl::StatusErrorCode::kAccess));
  EXPECT_EQ(writeError(bus, 1, reg::kId.address, 5, 1),
            code(dxl::StatusErrorCode::kAccess));
  EXPECT_EQ(readValue(bus, 1, reg::kMaxPositionLimit.address, 4), 3000u);
}

TEST(DynamixelBusSim, RefusesBadWritesWithTheServosErrorCodes) {
  DynamixelBusSim bus(kIds);
  ASSERT_EQ(writeError(bus, 1, reg::kMinPositionLimit.address, 1000, 4), 0);
  ASSERT_EQ(writeError(bus, 1, reg::kMaxPositionLimit.address, 3000, 4), 0);
  EXPECT_EQ(writeError(bus, 1, reg::kGoalPosition.address, 3001, 4),
            code(dxl::StatusErrorCode::kDataLimit));
  EXPECT_EQ(writeError(bus, 1, reg::kGoalPosition.address, 999, 4),
            code(dxl::StatusErrorCode::kDataLimit));
  EXPECT_EQ(writeError(bus, 1, reg::kGoalPosition.address, 3000, 4), 0);
  EXPECT_EQ(writeError(bus, 1, reg::kGoalPosition.address, 2000, 2),
            code(dxl::StatusErrorCode::kDataLength));
  EXPECT_EQ(writeError(bus, 1, reg::kTorqueEnable.address, 2, 1),
            code(dxl::StatusErrorCode::kDataRange));
  EXPECT_EQ(writeError(bus, 1, reg::kId.address, 253, 1),
            code(dxl::StatusErrorCode::kDataRange));
  EXPECT_EQ(writeError(bus, 1, reg::kPresentPosition.address, 5, 4),
            code(dxl::StatusErrorCode::kAccess));
  EXPECT_EQ(writeError(bus, 1, 14, 0, 1),  // reserved address
            code(dxl::StatusErrorCode::kAccess));
  EXPECT_EQ(errorOf(bus, dxl::readPacket(1, 140, 20)), code(dxl::StatusErrorCode::kAccess));
  // A refused write changes nothing, not even the fields before the bad one.
  EXPECT_EQ(errorOf(bus, dxl::writePacket(1, reg::kProfileAcceleration.address,
                                          [] {
                                            Bytes b = le(10, 4);
                                            const Bytes v = le(20, 4), g = le(4000, 4);
                                            b.insert(b.end(), v.begin(), v.end());
                                            b.insert(b.end(), g.begin(), g.end());
                                            return b;
                                          }())),
            code(dxl::StatusErrorCode::kDataLimit));
  EXPECT_EQ(readValue(bus, 1, reg::kProfileAcceleration.address, 4), 0u);
}

TEST(DynamixelBusSim, UnknownInstructionsGetTheInstructionError) {
  DynamixelBusSim bus(kIds);
  for (std::uint8_t inst : {dxl::instruction::kClear, std::uint8_t{0x77}, std::uint8_t{0x8A},
                            dxl::instruction::kBulkRead, dxl::instruction::kBulkWrite}) {
    EXPECT_EQ(errorOf(bus, dxl::buildInstruction(2, inst, Bytes{0x01})),
              code(dxl::StatusErrorCode::kInstruction))
        << int(inst);
  }
  EXPECT_TRUE(bus.feed(dxl::buildInstruction(dxl::kBroadcastId, 0x77, {})).empty());
}

TEST(DynamixelBusSim, CrcErrorsAreAnsweredAndGarbageIsSurvived) {
  DynamixelBusSim bus(kIds);
  Bytes ping = dxl::pingPacket(1);
  ping.back() ^= 0x01;
  EXPECT_EQ(errorOf(bus, ping), code(dxl::StatusErrorCode::kCrc));
  Bytes broadcast = dxl::pingPacket(dxl::kBroadcastId);
  broadcast.back() ^= 0x01;
  EXPECT_TRUE(bus.feed(broadcast).empty());

  std::mt19937 rng(7);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int round = 0; round < 50; ++round) {
    Bytes garbage(static_cast<std::size_t>(byte(rng)));
    for (auto& b : garbage) b = static_cast<std::uint8_t>(byte(rng));
    bus.feed(garbage);
    bus.resetReceiver();  // what the server does after a quiet line
    const Bytes request = dxl::readPacket(2, reg::kPresentPosition.address, 4);
    Bytes reply;
    for (std::uint8_t b : request) {  // one byte at a time
      const Bytes part = bus.feed(std::span<const std::uint8_t>(&b, 1));
      reply.insert(reply.end(), part.begin(), part.end());
    }
    const auto r = statuses(reply);
    ASSERT_EQ(r.size(), 1u) << "round " << round;
    EXPECT_EQ(r[0].id, 2);
    EXPECT_EQ(dxl::readLe(r[0].params), 2048u);
  }
}

TEST(DynamixelBusSim, StatusReturnLevelDecidesWhatIsAnswered) {
  DynamixelBusSim bus(kIds);
  // The new level already applies to the reply of the write that sets it.
  EXPECT_TRUE(bus.feed(dxl::writePacket(1, reg::kStatusReturnLevel.address, le(1, 1))).empty());
  EXPECT_EQ(bus.servo(1)->statusReturnLevel(), 1);
  EXPECT_TRUE(bus.feed(dxl::writePacket(1, reg::kGoalPosition.address, le(100, 4))).empty());
  EXPECT_EQ(bus.servo(1)->goalPositionTicks(), 100);
  EXPECT_EQ(statuses(bus.feed(dxl::readPacket(1, reg::kGoalPosition.address, 4))).size(), 1u);
  bus.feed(dxl::writePacket(1, reg::kStatusReturnLevel.address, le(0, 1)));
  EXPECT_TRUE(bus.feed(dxl::readPacket(1, reg::kGoalPosition.address, 4)).empty());
  EXPECT_EQ(statuses(bus.feed(dxl::pingPacket(1))).size(), 1u);
}

TEST(DynamixelBusSim, HardwareErrorShutsDownUntilReboot) {
  DynamixelBusSim bus(kIds);
  ASSERT_EQ(writeError(bus, 2, reg::kTorqueEnable.address, 1, 1), 0);
  bus.servo(2)->injectHardwareError(dxl::hardware_error::kOverload);
  EXPECT_FALSE(bus.servo(2)->torqueOn());
  const auto r = statuses(bus.feed(dxl::readPacket(2, reg::kHardwareErrorStatus.address, 1)));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].error, dxl::kHardwareAlertBit);
  EXPECT_EQ(r[0].params, Bytes{dxl::hardware_error::kOverload});
  EXPECT_EQ(writeError(bus, 2, reg::kTorqueEnable.address, 1, 1),
            dxl::kHardwareAlertBit | code(dxl::StatusErrorCode::kResultFail));
  EXPECT_EQ(errorOf(bus, dxl::rebootPacket(2)), dxl::kHardwareAlertBit);
  EXPECT_EQ(writeError(bus, 2, reg::kTorqueEnable.address, 1, 1), 0);
  EXPECT_TRUE(bus.servo(2)->torqueOn());
}

TEST(DynamixelBusSim, TorqueOnHoldsThePresentPosition) {
  DynamixelBusSim bus(kIds);
  bus.feed(dxl::writePacket(1, reg::kGoalPosition.address, le(3000, 4)));
  bus.advance(1.0);
  EXPECT_EQ(bus.servo(1)->presentPositionTicks(), 2048);  // torque off: nothing drives it
  bus.feed(dxl::writePacket(1, reg::kTorqueEnable.address, le(1, 1)));
  EXPECT_EQ(bus.servo(1)->goalPositionTicks(), 2048);
  bus.advance(1.0);
  EXPECT_EQ(bus.servo(1)->presentPositionTicks(), 2048);
}

// Profile Velocity 100 (0.229 rpm units) and Profile Acceleration 50 (214.577 rev/min^2 units):
// x(t) = v t - v^2 / (2 a) once at speed, in ticks (4096 per turn).
TEST(DynamixelBusSim, FollowsThePositionProfile) {
  DynamixelBusSim bus(kIds);
  bus.feed(dxl::writePacket(1, reg::kProfileAcceleration.address, le(50, 4)));
  bus.feed(dxl::writePacket(1, reg::kProfileVelocity.address, le(100, 4)));
  bus.feed(dxl::writePacket(1, reg::kTorqueEnable.address, le(1, 1)));
  ASSERT_EQ(writeError(bus, 1, reg::kGoalPosition.address, 4000, 4), 0);
  const double v = 100 * 0.229 / 60.0 * 4096.0;
  const double a = 50 * 214.577 / 3600.0 * 4096.0;
  const double dt = 0.001;
  for (int i = 0; i < 1000; ++i) bus.advance(dt);
  const double expected = 2048 + v * 1.0 - v * v / (2 * a);
  EXPECT_NEAR(bus.servo(1)->presentPositionTicks(), expected, 2.0);  // rounding + step error
  EXPECT_EQ(readValue(bus, 1, reg::kMoving.address, 1), 1u);
  EXPECT_NEAR(static_cast<std::int32_t>(readValue(bus, 1, xm430::kAddrPresentVelocity, 4)), 100, 1);
  for (int i = 0; i < 2000; ++i) bus.advance(dt);
  EXPECT_EQ(bus.servo(1)->presentPositionTicks(), 4000);
  EXPECT_EQ(readValue(bus, 1, reg::kMoving.address, 1), 0u);
  EXPECT_EQ(bus.servo(2)->presentPositionTicks(), 2048);  // torque off, untouched
}

// Bus Watchdog (address 98, 20 ms units; e-Manual): with torque on, a servo that hears no
// instruction for longer stops, reads -1 and refuses goals until the host writes 0.
TEST(DynamixelBusSim, BusWatchdogStopsAServoThatHearsNothing) {
  DynamixelBusSim bus(kIds);
  ASSERT_EQ(writeError(bus, 1, xm430::kAddrBusWatchdog, 10, 1), 0);  // 200 ms
  ASSERT_EQ(writeError(bus, 1, reg::kProfileVelocity.address, 20, 4), 0);  // ~310 ticks/s
  ASSERT_EQ(writeError(bus, 1, reg::kTorqueEnable.address, 1, 1), 0);
  ASSERT_EQ(writeError(bus, 1, reg::kGoalPosition.address, 4000, 4), 0);
  for (int i = 0; i < 19; ++i) bus.advance(0.01);
  EXPECT_EQ(readValue(bus, 1, xm430::kAddrBusWatchdog, 1), 10u) << "190 ms: not yet";
  for (int i = 0; i < 19; ++i) bus.advance(0.01);
  EXPECT_EQ(readValue(bus, 1, xm430::kAddrBusWatchdog, 1), 10u) << "the READ started it over";
  for (int i = 0; i < 21; ++i) bus.advance(0.01);
  EXPECT_EQ(readValue(bus, 1, xm430::kAddrBusWatchdog, 1), 0xFFu) << "210 ms of silence: fired";
  EXPECT_TRUE(bus.servo(1)->busWatchdogFired());
  EXPECT_TRUE(bus.servo(1)->torqueOn()) << "it stops; torque stays on";
  const std::int32_t stoppedAt = bus.servo(1)->presentPositionTicks();
  EXPECT_LT(stoppedAt, 4000);
  bus.advance(0.5);
  EXPECT_EQ(bus.servo(1)->presentPositionTicks(), stoppedAt);
  EXPECT_EQ(writeError(bus, 1, reg::kGoalPosition.address, 4000, 4),
            code(dxl::StatusErrorCode::kDataRange));
  ASSERT_EQ(writeError(bus, 1, xm430::kAddrBusWatchdog, 0, 1), 0);
  EXPECT_FALSE(bus.servo(1)->busWatchdogFired());
  EXPECT_EQ(writeError(bus, 1, reg::kGoalPosition.address, 4000, 4), 0);
  bus.advance(0.05);
  EXPECT_GT(bus.servo(1)->presentPositionTicks(), stoppedAt) << "cleared: it moves again";
}

TEST(DynamixelBusSim, BusWatchdogWatchesOnlyWithTorqueOnAndWhenArmed) {
  DynamixelBusSim bus(kIds);
  ASSERT_EQ(writeError(bus, 1, xm430::kAddrBusWatchdog, 1, 1), 0);  // 20 ms, torque off
  ASSERT_EQ(writeError(bus, 2, reg::kTorqueEnable.address, 1, 1), 0);  // torque on, not armed
  bus.advance(1.0);
  EXPECT_EQ(readValue(bus, 1, xm430::kAddrBusWatchdog, 1), 1u);
  EXPECT_EQ(readValue(bus, 2, xm430::kAddrBusWatchdog, 1), 0u);
  // Any well-formed packet on the line counts, also one for the other servo.
  ASSERT_EQ(writeError(bus, 1, reg::kTorqueEnable.address, 1, 1), 0);
  for (int i = 0; i < 10; ++i) {
    bus.advance(0.015);
    bus.feed(dxl::pingPacket(2));
  }
  EXPECT_FALSE(bus.servo(1)->busWatchdogFired());
}

}  // namespace
}  // namespace ballcloth::device
