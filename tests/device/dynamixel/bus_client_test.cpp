#include "device/dynamixel/bus_client.h"

#include <gtest/gtest.h>

#include "device/dynamixel/control_table.h"
#include "tests/support/fake_transport.h"
#include "tests/device/dynamixel/fake_servo_bus_support.h"
#include "tests/support/hex_support.h"

namespace ballcloth::device::dxl {
namespace {

using test::hex;
using test::toHex;

// A bus client on a fake transport with two fake X-series servos (ids 1 and 2). Timeouts are short
// because the fake answers at once; the retry count is the default.
class BusClientTest : public ::testing::Test {
 protected:
  BusClientTest() {
    auto t = std::make_unique<FakeTransport>("/dev/ttyFAKE");
    fake_ = t.get();
    fake_->open(57600);
    servos_ = std::make_unique<test::FakeServoBus>(*fake_);
    servos_->addServo(1);
    servos_->addServo(2);
    bus_ = std::make_unique<BusClient>(std::move(t), BusOptions{std::chrono::milliseconds(15), 2});
  }

  FakeTransport* fake_ = nullptr;
  std::unique_ptr<test::FakeServoBus> servos_;
  std::unique_ptr<BusClient> bus_;
};

TEST_F(BusClientTest, PingSendsHardwareMdPacketAndDecodesModelAndFirmware) {
  const auto r = bus_->ping(1);
  ASSERT_TRUE(r.ok()) << r.status.message;
  EXPECT_EQ(toHex(fake_->written()), "FF FF FD 00 01 03 00 01 19 4E");
  EXPECT_EQ(r.value.modelNumber, kXm430W210ModelNumber);
  EXPECT_EQ(r.value.firmwareVersion, 38);
}

TEST_F(BusClientTest, ReadPresentPositionOfHardwareMd) {
  servos_->setValue(1, reg::kPresentPosition.address, 4, 166);
  const auto r = bus_->read(1, reg::kPresentPosition);
  ASSERT_TRUE(r.ok()) << r.status.message;
  EXPECT_EQ(toHex(fake_->written()), "FF FF FD 00 01 07 00 02 84 00 04 00 1D 15");
  EXPECT_EQ(r.value, 166u);
}

TEST_F(BusClientTest, WriteGoalPositionOfHardwareMd) {
  const auto s = bus_->write(1, reg::kGoalPosition, 512);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(toHex(fake_->written()), "FF FF FD 00 01 09 00 03 74 00 00 02 00 00 CA 89");
  EXPECT_EQ(servos_->value(1, reg::kGoalPosition.address, 4), 512u);
}

TEST_F(BusClientTest, SyncReadOfHardwareMdCollectsBothServos) {
  servos_->setValue(1, reg::kPresentPosition.address, 4, 1000);
  servos_->setValue(2, reg::kPresentPosition.address, 4, 3000);
  const std::uint8_t ids[] = {1, 2};
  const auto r = bus_->syncRead(reg::kPresentPosition.address, 4, ids);
  ASSERT_TRUE(r.ok()) << r.status.message;
  EXPECT_EQ(toHex(fake_->written()), "FF FF FD 00 FE 09 00 82 84 00 04 00 01 02 CE FA");
  ASSERT_EQ(r.value.size(), 2u);
  EXPECT_EQ(readLe(r.value[0].data), 1000u);
  EXPECT_EQ(readLe(r.value[1].data), 3000u);
}

TEST_F(BusClientTest, SyncWriteOfHardwareMdAwaitsNoReply) {
  std::vector<SyncWriteEntry> e(2);
  e[0].id = 1;
  appendLe(e[0].data, 150, 4);
  e[1].id = 2;
  appendLe(e[1].data, 170, 4);
  const int readsBefore = fake_->readCount();
  const auto s = bus_->syncWrite(reg::kGoalPosition.address, 4, e);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(toHex(fake_->written()),
            "FF FF FD 00 FE 11 00 83 74 00 04 00 01 96 00 00 00 02 AA 00 00 00 82 87");
  EXPECT_EQ(fake_->readCount(), readsBefore);
  EXPECT_EQ(servos_->value(1, reg::kGoalPosition.address, 4), 150u);
  EXPECT_EQ(servos_->value(2, reg::kGoalPosition.address, 4), 170u);
}

TEST_F(BusClientTest, BroadcastWriteAndRebootAwaitNoReply) {
  const int readsBefore = fake_->readCount();
  EXPECT_TRUE(bus_->write(kBroadcastId, reg::kProfileVelocity, 50).ok());
  EXPECT_TRUE(bus_->reboot(kBroadcastId).ok());
  EXPECT_EQ(fake_->readCount(), readsBefore);
  EXPECT_EQ(servos_->value(2, reg::kProfileVelocity.address, 4), 50u);
}

TEST_F(BusClientTest, BroadcastReadAndBadIdsAreRefusedWithoutSending) {
  EXPECT_EQ(bus_->read(kBroadcastId, reg::kPresentPosition).status.error,
            BusError::kInvalidArgument);
  EXPECT_EQ(bus_->ping(253).status.error, BusError::kInvalidArgument);
  const std::uint8_t dup[] = {1, 1};
  EXPECT_EQ(bus_->syncRead(132, 4, dup).status.error, BusError::kInvalidArgument);
  EXPECT_TRUE(fake_->written().empty());
}

TEST_F(BusClientTest, FlushesStaleInputBeforeEachRequest) {
  // A late reply from an earlier request, still in the input buffer, must not be taken as the
  // answer: it says 999, the servo says 2048.
  fake_->pushInput(buildStatus(1, 0, hex("E7 03 00 00")));
  const int flushesBefore = fake_->flushCount();
  const auto r = bus_->read(1, reg::kPresentPosition);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.value, 2048u);
  EXPECT_EQ(fake_->flushCount(), flushesBefore + 1);
}

TEST_F(BusClientTest, SilentServoTimesOutAfterAllRetries) {
  servos_->silence(100);
  const auto r = bus_->ping(1);
  EXPECT_EQ(r.status.error, BusError::kTimeout);
  EXPECT_NE(r.status.message.find("no reply from servo 1"), std::string::npos) << r.status.message;
  EXPECT_NE(r.status.message.find("3 attempts"), std::string::npos);
  EXPECT_NE(r.status.message.find("baud rate"), std::string::npos);
  EXPECT_EQ(fake_->writes().size(), 3u);
  EXPECT_EQ(bus_->stats().timeouts, 3u);
}

TEST_F(BusClientTest, OneLostReplyIsRecoveredByARetry) {
  servos_->silence(1);
  const auto r = bus_->ping(2);
  ASSERT_TRUE(r.ok()) << r.status.message;
  EXPECT_EQ(fake_->writes().size(), 2u);
  EXPECT_EQ(bus_->stats().retries, 1u);
}

TEST_F(BusClientTest, CorruptRepliesAreRetriedThenReported) {
  servos_->corrupt(1);
  EXPECT_TRUE(bus_->read(1, reg::kPresentPosition).ok());
  servos_->corrupt(10);
  const auto r = bus_->read(1, reg::kPresentPosition);
  EXPECT_EQ(r.status.error, BusError::kCorrupt);
  EXPECT_NE(r.status.message.find("corrupted"), std::string::npos);
  EXPECT_GE(bus_->stats().corruptReplies, 4u);
}

TEST_F(BusClientTest, TruncatedReplyTimesOutAsIncomplete) {
  servos_->truncate(10);
  const auto r = bus_->read(1, reg::kPresentPosition);
  EXPECT_EQ(r.status.error, BusError::kTimeout);
  EXPECT_NE(r.status.message.find("no complete reply"), std::string::npos) << r.status.message;
}

TEST_F(BusClientTest, GarbageAndByteAtATimeDeliveryStillParse) {
  servos_->setGarbage(hex("00 FF FF 12 FF FF FD 07 55"));
  servos_->setBytewise(true);
  servos_->setValue(2, reg::kPresentPosition.address, 4, 4095);
  const auto r = bus_->read(2, reg::kPresentPosition);
  ASSERT_TRUE(r.ok()) << r.status.message;
  EXPECT_EQ(r.value, 4095u);
}

TEST_F(BusClientTest, StatusFromAnotherIdIsIgnored) {
  servos_->setStrayId(7);
  const auto r = bus_->ping(1);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(bus_->stats().strayPackets, 1u);
}

TEST_F(BusClientTest, ServoErrorIsFinalAndDecoded) {
  servos_->setErrorByte(1, 0x04);
  const auto r = bus_->read(1, reg::kPresentPosition);
  EXPECT_EQ(r.status.error, BusError::kServoError);
  EXPECT_NE(r.status.message.find("servo 1: data range error"), std::string::npos);
  EXPECT_EQ(fake_->writes().size(), 1u);  // not retried
}

TEST_F(BusClientTest, HardwareAlertKeepsTheDataAndFlagsIt) {
  servos_->setErrorByte(1, 0x80);
  servos_->setValue(1, reg::kPresentPosition.address, 4, 1234);
  const auto r = bus_->read(1, reg::kPresentPosition);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.value, 1234u);
  EXPECT_TRUE(r.status.hardwareAlert());
  EXPECT_NE(r.status.message.find("Hardware Error Status"), std::string::npos);
}

TEST_F(BusClientTest, EepromWriteWithTorqueOnIsAnAccessError) {
  ASSERT_TRUE(bus_->write(1, reg::kTorqueEnable, 1).ok());
  const auto s = bus_->write(1, reg::kMaxPositionLimit, 3000);
  EXPECT_EQ(s.error, BusError::kServoError);
  EXPECT_NE(s.message.find("torque off"), std::string::npos);
  ASSERT_TRUE(bus_->write(1, reg::kTorqueEnable, 0).ok());
  EXPECT_TRUE(bus_->write(1, reg::kMaxPositionLimit, 3000).ok());
}

TEST_F(BusClientTest, SyncReadRetriesWhileOneServoIsMissing) {
  servos_->silenceServo(2, 1);  // servo 2 misses the first request only
  const std::uint8_t ids[] = {1, 2};
  const auto r = bus_->syncRead(reg::kPresentPosition.address, 4, ids);
  ASSERT_TRUE(r.ok()) << r.status.message;
  EXPECT_EQ(fake_->writes().size(), 2u);
  servos_->silenceServo(2, 100);
  const auto missing = bus_->syncRead(reg::kPresentPosition.address, 4, ids);
  EXPECT_EQ(missing.status.error, BusError::kTimeout);
  EXPECT_EQ(missing.status.id, 2);
  EXPECT_TRUE(missing.value[0].status.ok());
  EXPECT_EQ(readLe(missing.value[0].data), 2048u);
}

TEST_F(BusClientTest, RebootAnswersAndClearsTorque) {
  ASSERT_TRUE(bus_->write(2, reg::kTorqueEnable, 1).ok());
  ASSERT_TRUE(bus_->reboot(2).ok());
  EXPECT_EQ(servos_->value(2, reg::kTorqueEnable.address, 1), 0u);
}

TEST_F(BusClientTest, UnpluggedTransportIsReportedNotRetried) {
  fake_->unplug();
  const auto r = bus_->ping(1);
  EXPECT_EQ(r.status.error, BusError::kTransport);
  EXPECT_NE(r.status.message.find("/dev/ttyFAKE"), std::string::npos);
  EXPECT_NE(r.status.message.find("unplugged"), std::string::npos) << r.status.message;
}

TEST_F(BusClientTest, ReadErrorMidRequestIsATransportFailure) {
  fake_->failNextRead(TransportError::kIo);
  servos_->silence(1);
  const auto r = bus_->ping(1);
  EXPECT_EQ(r.status.error, BusError::kTransport);
}

}  // namespace
}  // namespace ballcloth::device::dxl
