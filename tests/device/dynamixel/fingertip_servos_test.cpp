#include "device/dynamixel/fingertip_servos.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "device/dynamixel/control_table.h"
#include "device/dynamixel/packet_parser.h"
#include "device/dynamixel/status_error.h"
#include "tests/support/emulated_servo_bus.h"
#include "tests/support/fake_transport.h"

namespace ballcloth::device::dxl {
namespace {

// Closed form of the slider mapping of docs/hardware.md 5 with the default pinion (r = 10 mm):
// one turn (4096 ticks) moves the fingertip 2*pi*r.
double ticksForMm(double zMm, int sign = 1, int zero = 2048) {
  return zero + sign * zMm * 4096.0 / (2.0 * std::numbers::pi * 10.0);
}

// The driver on the emulated bus of ballcloth-sim (two XM430 servos, ids 1 and 2), its clock
// standing still so that nothing moves unless a test places it.
class FingertipServosTest : public ::testing::Test {
 protected:
  FingertipServosTest() {
    auto t = std::make_unique<FakeTransport>();
    fake_ = t.get();
    fake_->open(57600);
    servos_.attach(*fake_);
    bus_ = std::make_unique<BusClient>(std::move(t), BusOptions{std::chrono::milliseconds(15), 1});
    driver_ = std::make_unique<FingertipServos>(*bus_, FingertipCalibration{});
  }

  // The instruction packets written so far.
  std::vector<Packet> sent() const {
    PacketParser parser(PacketParser::Direction::kInstruction);
    std::vector<Packet> out;
    for (const auto& r : parser.feed(fake_->written())) out.push_back(r.packet);
    return out;
  }

  // A whole register of one servo, as the emulator holds it.
  std::int64_t value(std::uint8_t id, Register r) {
    return servos_.with([&](DynamixelBusSim& b) {
      return static_cast<std::int64_t>(readLe(b.servo(id)->read(r.address, r.size).params));
    });
  }

  EmulatedServoBus servos_;
  FakeTransport* fake_ = nullptr;
  std::unique_ptr<BusClient> bus_;
  std::unique_ptr<FingertipServos> driver_;
};

TEST_F(FingertipServosTest, GoalsGoOutInOneSyncWriteWithCalibratedTicks) {
  ASSERT_TRUE(driver_->setGoalsMm({5.0, -12.5}).ok());
  const auto packets = sent();
  ASSERT_EQ(packets.size(), 1u);
  EXPECT_EQ(packets[0].instruction, instruction::kSyncWrite);
  EXPECT_EQ(packets[0].id, kBroadcastId);
  EXPECT_EQ(value(1, reg::kGoalPosition),
            std::lround(ticksForMm(5.0)));
  EXPECT_EQ(value(2, reg::kGoalPosition),
            std::lround(ticksForMm(-12.5)));
}

TEST_F(FingertipServosTest, PresentPositionsComeBackFromOneSyncRead) {
  servos_.placeServo(1, 2048 + 300);
  servos_.placeServo(2, 2048 - 100);
  const auto r = driver_->presentMm();
  ASSERT_TRUE(r.ok()) << r.status.message;
  const auto packets = sent();
  ASSERT_EQ(packets.size(), 1u);
  EXPECT_EQ(packets[0].instruction, instruction::kSyncRead);
  const double mmPerTick = 2.0 * std::numbers::pi * 10.0 / 4096.0;
  EXPECT_NEAR(r.value[0], 300 * mmPerTick, 1e-12);
  EXPECT_NEAR(r.value[1], -100 * mmPerTick, 1e-12);
}

TEST_F(FingertipServosTest, SignAndZeroOfEachFingerAreApplied) {
  FingertipCalibration c;
  c.fingers[0].sign = -1;
  c.fingers[0].zeroTicks = 1000;
  c.fingers[1].mmPerTick = 0.01;
  driver_->setCalibration(c);
  ASSERT_TRUE(driver_->setGoalsMm({2.0, 3.0}).ok());
  EXPECT_EQ(value(1, reg::kGoalPosition),
            std::lround(ticksForMm(2.0, -1, 1000)));
  EXPECT_EQ(value(2, reg::kGoalPosition), 2048 + 300);
  servos_.placeServo(1, 900);
  const auto r = driver_->presentMm();
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.value[0], 100 * c.fingers[0].mmPerTick, 1e-12);  // below zero, sign -1: up
}

TEST_F(FingertipServosTest, GoalBeyondOneTurnIsRefusedAndNothingIsSent) {
  EXPECT_EQ(driver_->setGoalsMm({0.0, 40.0}).error, BusError::kInvalidArgument);  // > 32.2 mm
  EXPECT_EQ(driver_->setGoalsMm({std::nan(""), 0.0}).error, BusError::kInvalidArgument);
  EXPECT_EQ(driver_->setGoalTicks({-1, 0}).error, BusError::kInvalidArgument);
  EXPECT_TRUE(fake_->written().empty());
}

TEST_F(FingertipServosTest, TorqueOnAndOffForBothInOneWrite) {
  ASSERT_TRUE(driver_->setTorque(true).ok());
  EXPECT_EQ(sent().size(), 1u);
  EXPECT_EQ(value(1, reg::kTorqueEnable), 1u);
  EXPECT_EQ(value(2, reg::kTorqueEnable), 1u);
  auto on = driver_->torqueEnabled();
  ASSERT_TRUE(on.ok());
  EXPECT_TRUE(on.value);
  ASSERT_TRUE(driver_->setTorque(false).ok());
  EXPECT_EQ(value(2, reg::kTorqueEnable), 0u);
  on = driver_->torqueEnabled();
  EXPECT_FALSE(on.value);
}

TEST_F(FingertipServosTest, HardwareErrorStatusOfBoth) {
  servos_.with([](DynamixelBusSim& b) { b.servo(2)->injectHardwareError(hardware_error::kOverload); });
  const auto r = driver_->hardwareErrors();
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.value[0], 0);
  EXPECT_EQ(r.value[1], hardware_error::kOverload);
}

TEST_F(FingertipServosTest, PositionLimitsWrittenWithTorqueOffToMatchTravel) {
  FingertipCalibration c;
  c.fingers[1].sign = -1;  // finger 2 mounted the other way: min and max ticks swap
  driver_->setCalibration(c);
  ASSERT_TRUE(driver_->setTorque(true).ok());
  ASSERT_TRUE(driver_->writePositionLimits(-20.0, 20.0).ok());
  EXPECT_EQ(value(1, reg::kTorqueEnable), 0u);
  const auto lo = std::lround(ticksForMm(-20.0));
  const auto hi = std::lround(ticksForMm(20.0));
  EXPECT_EQ(value(1, reg::kMinPositionLimit), lo);
  EXPECT_EQ(value(1, reg::kMaxPositionLimit), hi);
  EXPECT_EQ(value(2, reg::kMinPositionLimit),
            std::lround(ticksForMm(20.0, -1)));
  EXPECT_EQ(value(2, reg::kMaxPositionLimit),
            std::lround(ticksForMm(-20.0, -1)));
}

TEST_F(FingertipServosTest, PositionLimitsBeyondOneTurnAreRefused) {
  const auto s = driver_->writePositionLimits(-40.0, 40.0);
  EXPECT_EQ(s.error, BusError::kInvalidArgument);
  EXPECT_NE(s.message.find("outside 0..4095"), std::string::npos);
  EXPECT_EQ(driver_->writePositionLimits(5.0, 5.0).error, BusError::kInvalidArgument);
}

TEST_F(FingertipServosTest, PingBothAndReportTheSilentOne) {
  auto r = driver_->ping();
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.value[1].modelNumber, kXm430W210ModelNumber);
  // Servo 2 off the bus (unpowered).
  servos_.with([](DynamixelBusSim& b) { std::erase_if(b.servos(), [](auto& s) { return s.id() == 2; }); });
  r = driver_->ping();
  EXPECT_EQ(r.status.error, BusError::kTimeout);
  EXPECT_EQ(r.status.id, 2);
}

}  // namespace
}  // namespace ballcloth::device::dxl
