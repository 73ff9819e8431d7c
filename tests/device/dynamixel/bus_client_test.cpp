#include "device/dynamixel/bus_client.h"

#include <gtest/gtest.h>

#include "device/dynamixel/control_table.h"
#include "tests/support/emulated_servo_bus.h"
#include "tests/support/fake_transport.h"
#include "tests/support/fault_injecting_transport.h"
#include "tests/support/hex_support.h"
#include "tests/support/manual_clock.h"

namespace ballcloth::device::dxl {
namespace {

using test::hex;
using test::toHex;
using Fault = FaultInjectingTransport::PacketFault;

// A bus client talking to the emulated bus of ballcloth-sim (two XM430 servos, ids 1 and 2) through
// a fault injector. The emulator's clock stands still, so nothing moves unless a test places it.
// The client's reply timeouts and the injector's delays run on a ManualClock that moves to a
// wait's deadline at once (autoAdvance): a reply that does not come times out in the test's time,
// exactly and without sleeping, whatever the load. The retry count is the default.
class BusClientTest : public ::testing::Test {
 protected:
  BusClientTest() {
    clock_->autoAdvance(true);
    auto fake = std::make_unique<FakeTransport>("/dev/ttyFAKE", clock_);
    fake_ = fake.get();
    fake_->open(57600);
    servos_.attach(*fake_);
    auto faults = std::make_unique<FaultInjectingTransport>(std::move(fake), clock_);
    faults_ = faults.get();
    bus_ = std::make_unique<BusClient>(std::move(faults),
                                       BusOptions{std::chrono::milliseconds(15), 2}, clock_);
  }

  std::shared_ptr<ManualClock> clock_ = std::make_shared<ManualClock>();

  EmulatedServoBus servos_;
  FakeTransport* fake_ = nullptr;  // the wire: what reached the servos
  FaultInjectingTransport* faults_ = nullptr;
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
  servos_.placeServo(1, 166);
  const auto r = bus_->read(1, reg::kPresentPosition);
  ASSERT_TRUE(r.ok()) << r.status.message;
  EXPECT_EQ(toHex(fake_->written()), "FF FF FD 00 01 07 00 02 84 00 04 00 1D 15");
  EXPECT_EQ(r.value, 166u);
}

TEST_F(BusClientTest, WriteGoalPositionOfHardwareMd) {
  const auto s = bus_->write(1, reg::kGoalPosition, 512);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(toHex(fake_->written()), "FF FF FD 00 01 09 00 03 74 00 00 02 00 00 CA 89");
  EXPECT_EQ(servos_.with([](DynamixelBusSim& b) { return b.servo(1)->goalPositionTicks(); }), 512);
}

TEST_F(BusClientTest, SyncReadOfHardwareMdCollectsBothServos) {
  servos_.placeServo(1, 1000);
  servos_.placeServo(2, 3000);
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
  servos_.with([](DynamixelBusSim& b) {
    EXPECT_EQ(b.servo(1)->goalPositionTicks(), 150);
    EXPECT_EQ(b.servo(2)->goalPositionTicks(), 170);
  });
}

TEST_F(BusClientTest, BroadcastWriteAndRebootAwaitNoReply) {
  const int readsBefore = fake_->readCount();
  EXPECT_TRUE(bus_->write(kBroadcastId, reg::kProfileVelocity, 50).ok());
  auto profileVelocity = [this] {
    return servos_.with([](DynamixelBusSim& b) {
      return readLe(b.servo(2)->read(reg::kProfileVelocity.address, 4).params);
    });
  };
  EXPECT_EQ(profileVelocity(), 50u);
  EXPECT_TRUE(bus_->reboot(kBroadcastId).ok());
  EXPECT_EQ(fake_->readCount(), readsBefore);
  EXPECT_EQ(profileVelocity(), 0u) << "a reboot restores the RAM defaults";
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

TEST_F(BusClientTest, ReplyLaterThanTheTimeoutCountsAsLost) {
  // The first reply comes 60 ms late, long after the 15 ms wait: the retry's reply is the answer,
  // and the late one, still on its way during the retry, does not hold it up.
  faults_->setDelay(std::chrono::milliseconds(60));
  faults_->delayReplies(1);
  const double before = clock_->nowS();
  const auto r = bus_->ping(1);
  ASSERT_TRUE(r.ok()) << r.status.message;
  EXPECT_NEAR(clock_->nowS() - before, 0.015, 1e-9) << "one timeout, then the retry's answer";
  EXPECT_EQ(bus_->stats().timeouts, 1u);
  EXPECT_EQ(bus_->stats().retries, 1u);
  EXPECT_EQ(fake_->writes().size(), 2u);
}

TEST_F(BusClientTest, SilentServoTimesOutAfterAllRetries) {
  faults_->setSilent(true);
  const double before = clock_->nowS();
  const auto r = bus_->ping(1);
  EXPECT_EQ(r.status.error, BusError::kTimeout);
  EXPECT_NEAR(clock_->nowS() - before, 0.045, 1e-9) << "three attempts of 15 ms";
  EXPECT_NE(r.status.message.find("no reply from servo 1"), std::string::npos) << r.status.message;
  EXPECT_NE(r.status.message.find("3 attempts"), std::string::npos);
  EXPECT_NE(r.status.message.find("baud rate"), std::string::npos);
  EXPECT_EQ(fake_->writes().size(), 3u);
  EXPECT_EQ(bus_->stats().timeouts, 3u);
  EXPECT_EQ(faults_->droppedReplies(), 3);
}

TEST_F(BusClientTest, OneLostReplyIsRecoveredByARetry) {
  faults_->dropReplies(1);
  const auto r = bus_->ping(2);
  ASSERT_TRUE(r.ok()) << r.status.message;
  EXPECT_EQ(fake_->writes().size(), 2u);
  EXPECT_EQ(bus_->stats().retries, 1u);
}

TEST_F(BusClientTest, OneLostInstructionIsRecoveredByARetry) {
  faults_->dropWrites(1);
  const auto r = bus_->ping(2);
  ASSERT_TRUE(r.ok()) << r.status.message;
  EXPECT_EQ(fake_->writes().size(), 1u) << "only the retry reached the servos";
  EXPECT_EQ(bus_->stats().retries, 1u);
}

TEST_F(BusClientTest, CorruptRepliesAreRetriedThenReported) {
  faults_->corruptReplies(1);
  EXPECT_TRUE(bus_->read(1, reg::kPresentPosition).ok());
  faults_->corruptReplies(10);
  const auto r = bus_->read(1, reg::kPresentPosition);
  EXPECT_EQ(r.status.error, BusError::kCorrupt);
  EXPECT_NE(r.status.message.find("corrupted"), std::string::npos);
  EXPECT_GE(bus_->stats().corruptReplies, 4u);
}

TEST_F(BusClientTest, CorruptedInstructionIsAnsweredWithTheServosCrcError) {
  // The servo itself sees the bad CRC and says so in its status: a servo error, final.
  faults_->corruptWrites(1);
  const auto r = bus_->read(1, reg::kPresentPosition);
  EXPECT_EQ(r.status.error, BusError::kServoError);
  EXPECT_NE(r.status.message.find("CRC error"), std::string::npos) << r.status.message;
  EXPECT_EQ(servos_.with([](DynamixelBusSim& b) { return b.stats().crcErrors; }), 1u);
}

TEST_F(BusClientTest, TruncatedReplyTimesOutAsIncomplete) {
  faults_->truncateReplies(10);
  const auto r = bus_->read(1, reg::kPresentPosition);
  EXPECT_EQ(r.status.error, BusError::kTimeout);
  EXPECT_NE(r.status.message.find("no complete reply"), std::string::npos) << r.status.message;
}

TEST_F(BusClientTest, LostBytesMidReplyAreRecoveredByARetry) {
  faults_->dropReplyBytes(2);  // the header of the first reply: that packet is never seen
  const auto r = bus_->read(2, reg::kPresentPosition);
  ASSERT_TRUE(r.ok()) << r.status.message;
  EXPECT_EQ(r.value, 2048u);
  EXPECT_EQ(bus_->stats().retries, 1u);
}

TEST_F(BusClientTest, GarbageAndByteAtATimeDeliveryStillParse) {
  faults_->injectBeforeNextReply(hex("00 FF FF 12 FF FF FD 07 55"));
  faults_->setMaxBytesPerRead(1);
  servos_.placeServo(2, 4095);
  const auto r = bus_->read(2, reg::kPresentPosition);
  ASSERT_TRUE(r.ok()) << r.status.message;
  EXPECT_EQ(r.value, 4095u);
}

TEST_F(BusClientTest, StatusFromAnotherIdIsIgnored) {
  faults_->injectBeforeNextReply(buildStatus(7, 0, hex("E6 03 26")));
  const auto r = bus_->ping(1);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(bus_->stats().strayPackets, 1u);
}

TEST_F(BusClientTest, ServoErrorIsFinalAndDecoded) {
  // Profile Velocity tops out at 32767: the servo refuses 40000 with a data range error.
  const auto s = bus_->write(1, reg::kProfileVelocity, 40000);
  EXPECT_EQ(s.error, BusError::kServoError);
  EXPECT_NE(s.message.find("servo 1: data range error"), std::string::npos) << s.message;
  EXPECT_EQ(fake_->writes().size(), 1u);  // not retried
}

TEST_F(BusClientTest, HardwareAlertKeepsTheDataAndFlagsIt) {
  servos_.placeServo(1, 1234);
  servos_.with([](DynamixelBusSim& b) { b.servo(1)->injectHardwareError(0x20); });  // overload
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
  faults_->scheduleReplies({Fault::kPass, Fault::kDrop});  // servo 2 misses the first request only
  const std::uint8_t ids[] = {1, 2};
  const auto r = bus_->syncRead(reg::kPresentPosition.address, 4, ids);
  ASSERT_TRUE(r.ok()) << r.status.message;
  EXPECT_EQ(fake_->writes().size(), 2u);
  // Servo 2 off the bus (unpowered): servo 1 still answers every attempt.
  servos_.with([](DynamixelBusSim& b) { std::erase_if(b.servos(), [](auto& s) { return s.id() == 2; }); });
  const auto missing = bus_->syncRead(reg::kPresentPosition.address, 4, ids);
  EXPECT_EQ(missing.status.error, BusError::kTimeout);
  EXPECT_EQ(missing.status.id, 2);
  EXPECT_TRUE(missing.value[0].status.ok());
  EXPECT_EQ(readLe(missing.value[0].data), 2048u);
}

TEST_F(BusClientTest, RebootAnswersAndClearsTorque) {
  ASSERT_TRUE(bus_->write(2, reg::kTorqueEnable, 1).ok());
  ASSERT_TRUE(bus_->reboot(2).ok());
  EXPECT_FALSE(servos_.with([](DynamixelBusSim& b) { return b.servo(2)->torqueOn(); }));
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
  const auto r = bus_->ping(1);
  EXPECT_EQ(r.status.error, BusError::kTransport);
}

}  // namespace
}  // namespace ballcloth::device::dxl
