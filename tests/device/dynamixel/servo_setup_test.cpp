// Servo set-up against the emulated servo bus of ballcloth-sim on an in-memory line: the table,
// an ID and a baud change verified at the new value, EEPROM refused with torque on, limits, reboot.
#include "device/dynamixel/servo_setup.h"

#include <gtest/gtest.h>

#include "tests/support/emulated_servo_bus.h"
#include "tests/support/fake_transport.h"

namespace ballcloth::device::dxl {
namespace {

class ServoSetupTest : public ::testing::Test {
 protected:
  ServoSetupTest() {
    auto t = std::make_unique<FakeTransport>();
    fake_ = t.get();
    fake_->open(57600);
    servos_.attach(*fake_);
    bus_ = std::make_unique<BusClient>(std::move(t), BusOptions{std::chrono::milliseconds(15), 1});
    setupPtr_ = std::make_unique<ServoSetup>(*bus_);
  }

  EmulatedServoBus servos_{{1, 2}};
  FakeTransport* fake_ = nullptr;
  std::unique_ptr<BusClient> bus_;
  std::unique_ptr<ServoSetup> setupPtr_;
  ServoSetup& setup() { return *setupPtr_; }
};

TEST_F(ServoSetupTest, ReadsTheWholeTableWithNamesAndUnits) {
  servos_.with([](DynamixelBusSim& b) { b.servo(2)->write(9, std::vector<std::uint8_t>{100}); });
  const auto table = setup().readTable(2);
  ASSERT_TRUE(table.ok()) << table.status.message;
  ASSERT_EQ(table.value.size(), xm430::fields().size());
  const auto byName = [&](const std::string& name) {
    for (const TableRow& r : table.value) {
      if (name == r.field.name) return r;
    }
    ADD_FAILURE() << name;
    return TableRow{};
  };
  EXPECT_EQ(byName("Model Number").raw, kXm430W210ModelNumber);
  EXPECT_EQ(byName("ID").raw, 2);
  const TableRow delay = byName("Return Delay Time");
  EXPECT_EQ(delay.raw, 100);
  EXPECT_DOUBLE_EQ(delay.value, 200.0);
  EXPECT_STREQ(delay.field.unit, "us");
  EXPECT_EQ(delay.field.access, xm430::Access::kEeprom);
  EXPECT_EQ(byName("Present Position").raw, 2048);
  EXPECT_EQ(byName("Torque Enable").field.access, xm430::Access::kRam);
}

TEST_F(ServoSetupTest, AnIdChangeIsVerifiedAtTheNewId) {
  const SetupResult r = setup().setId(1, 5);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NE(r.verified.find("answers at ID 5"), std::string::npos);
  EXPECT_TRUE(bus_->ping(5).ok());
  EXPECT_FALSE(bus_->ping(1).ok());
}

TEST_F(ServoSetupTest, ATakenIdIsRefused) {
  const SetupResult r = setup().setId(1, 2);
  EXPECT_EQ(r.error, SetupError::kIdTaken);
  EXPECT_TRUE(bus_->ping(1).ok()) << "nothing was written";
  EXPECT_EQ(setup().setId(1, 253).error, SetupError::kInvalidArgument);
}

TEST_F(ServoSetupTest, EepromWritesAreRefusedWithTorqueOn) {
  ASSERT_TRUE(setup().setTorque(1, true).ok());
  for (const SetupResult& r : {setup().setId(1, 9), setup().setBaud(1, 1000000),
                               setup().setLimits(1, 100, 4000)}) {
    EXPECT_EQ(r.error, SetupError::kTorqueOn);
    EXPECT_NE(r.message.find("torque on"), std::string::npos) << r.message;
  }
  EXPECT_EQ(servos_.with([](DynamixelBusSim& b) { return b.servo(1)->listenBaud(); }), 57600);
  ASSERT_TRUE(setup().setTorque(1, false).ok());
  EXPECT_TRUE(setup().setLimits(1, 100, 4000).ok());
}

TEST_F(ServoSetupTest, ABaudChangeIsVerifiedAtTheNewBaudAndThePortFollows) {
  const SetupResult r = setup().setBaud(2, 1000000);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(fake_->baud(), 1000000);
  EXPECT_TRUE(bus_->ping(2).ok());
  EXPECT_FALSE(bus_->ping(1).ok()) << "servo 1 stayed at 57600";
  EXPECT_EQ(setup().setBaud(2, 123).error, SetupError::kInvalidArgument);
}

TEST_F(ServoSetupTest, LimitsAreWrittenAndReadBack) {
  const SetupResult r = setup().setLimits(1, 1024, 3072);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(bus_->read(1, reg::kMinPositionLimit).value, 1024u);
  EXPECT_EQ(bus_->read(1, reg::kMaxPositionLimit).value, 3072u);
  EXPECT_EQ(setup().setLimits(1, 3000, 2000).error, SetupError::kInvalidArgument);
  EXPECT_EQ(setup().setLimits(1, 0, 4096).error, SetupError::kInvalidArgument);
}

TEST_F(ServoSetupTest, RebootClearsAHardwareAlertAndTheServoComesBack) {
  servos_.with([](DynamixelBusSim& b) { b.servo(1)->injectHardwareError(0x04); });
  EXPECT_TRUE(bus_->ping(1).status.hardwareAlert());
  const SetupResult r = setup().reboot(1);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_FALSE(bus_->ping(1).status.hardwareAlert());
}

TEST_F(ServoSetupTest, AMissingServoIsABusError) {
  EXPECT_EQ(setup().setLimits(7, 0, 100).error, SetupError::kBus);
  EXPECT_FALSE(setup().readTable(7).ok());
}

}  // namespace
}  // namespace ballcloth::device::dxl
