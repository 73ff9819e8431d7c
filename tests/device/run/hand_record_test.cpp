#include "device/run/hand_record.h"

#include <gtest/gtest.h>

namespace ballcloth::device {
namespace {

TEST(HandRecord, TheSerialHandRecordsItsPortsAndCalibration) {
  HandOptions o;
  o.kind = HandKind::kSerial;
  o.serial.servoPort = "/dev/ttyUSB0";
  o.serial.imuPort = "/dev/rfcomm0";
  o.serial.servoBaud = 1000000;
  o.serial.imuBaud = 0;
  o.calibration.fingers[1].sign = -1;
  o.simulated.timeScale = 0.0;  // not this hand's: not recorded
  const HandRecord r = handRecord(o, "serial hand: servos on /dev/ttyUSB0, IMU on /dev/rfcomm0");
  EXPECT_EQ(r.ports.kind, HandKind::kSerial);
  EXPECT_EQ(r.ports.servoPort, "/dev/ttyUSB0");
  EXPECT_EQ(r.ports.imuPort, "/dev/rfcomm0");
  EXPECT_EQ(r.ports.servoBaud, 1000000);
  EXPECT_EQ(r.ports.imuBaud, 0);
  EXPECT_FALSE(r.ports.simulated);
  EXPECT_EQ(r.ports.description, "serial hand: servos on /dev/ttyUSB0, IMU on /dev/rfcomm0");
  ASSERT_TRUE(r.calibration);
  EXPECT_EQ(r.calibration->fingers[1].sign, -1);
}

TEST(HandRecord, TheSimulatedHandRecordsWhatChangesItsMeasurementsAndNoCalibration) {
  HandOptions o;
  o.kind = HandKind::kSimulated;
  o.simulated.timeScale = 0.0;
  o.simulated.imuRateHz = 100.0;
  o.simulated.imu.rollingEfficiency = 0.8;
  o.simulated.imu.gyroNoiseDps = 0.25;
  o.simulated.imu.seed = 9;
  o.serial.servoPort = "/dev/ttyUSB0";  // not this hand's
  const HandRecord r = handRecord(o, "simulated hand");
  EXPECT_EQ(r.ports.kind, HandKind::kSimulated);
  ASSERT_TRUE(r.ports.simulated);
  BenchModel bench;
  bench.imuRateHz = 100.0;
  bench.spinEfficiency = 0.8;
  bench.gyroNoiseDps = 0.25;
  bench.preset = "ideal+overrides";
  EXPECT_EQ(*r.ports.simulated, (SimulatedHandRecord{0.0, 9, bench}));
  EXPECT_EQ(r.ports.servoPort, "");
  EXPECT_FALSE(r.calibration);
}

TEST(HandRecord, AReplayRecordsItsFolder) {
  HandOptions o;
  o.kind = HandKind::kReplay;
  o.replayDir = "/data/20261215-050000";
  const HandRecord r = handRecord(o, "replay");
  EXPECT_EQ(r.ports.kind, HandKind::kReplay);
  EXPECT_EQ(r.ports.replayDir, "/data/20261215-050000");
  EXPECT_FALSE(r.ports.simulated);
  EXPECT_FALSE(r.calibration);
}

}  // namespace
}  // namespace ballcloth::device
