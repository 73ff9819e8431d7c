// The IMU bring-up commands against ballcloth-sim's IMU (WitmotionImuSim) on an in-memory port,
// with a fault injector in front where the link must misbehave, and its ball on the emulated servo
// bus where a fingertip must move. Most tests run the emulator and the listening windows on one
// manual clock that jumps to each wait's deadline (JumpingClock); the two in which another thread
// acts during the window (the IMU falls silent, a fingertip moves) run on the steady clock, a
// second and a half at most. Every check is on counts and values, never on how long something
// took.
#include "device/witmotion/imu_setup.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "device/dynamixel/bus_client.h"
#include "device/dynamixel/fingertip_servos.h"
#include "device/witmotion/commands.h"
#include "tests/support/emulated_imu.h"
#include "tests/support/emulated_servo_bus.h"
#include "tests/support/fault_injecting_transport.h"
#include "tests/support/forwarding_transport.h"
#include "tests/support/manual_clock.h"

namespace ballcloth::device::wit {
namespace {

constexpr char kPort[] = "/dev/rfcomm0";

std::unique_ptr<EmulatedImu> emulatedImu(double rateHz, int baud, ImuModel imuModel = {},
                                         EmulatedImu::PresentTicks ticks = {},
                                         std::shared_ptr<Clock> clock = steadyClock()) {
  return std::make_unique<EmulatedImu>(kPort, WitmotionImuSim(model::Params{}, imuModel, rateHz),
                                       baud, std::move(ticks), std::move(clock));
}

// The sensor and the measurement on one clock that jumps to each wait's deadline: the rates and
// frame counts measured are the sensor's, whatever else the machine is doing.
struct JumpingClock {
  std::shared_ptr<ManualClock> clock = [] {
    auto c = std::make_shared<ManualClock>();
    c->autoAdvance(true);
    return c;
  }();
};

TEST(ImuSetup, InfoCountsTheFramesAndMeasuresTheRate) {
  const JumpingClock time;
  auto imu = emulatedImu(50.0, 115200, {}, {}, time.clock);
  int baud = 0;
  ASSERT_EQ(openImu(*imu, 0, &baud, *time.clock), "");
  EXPECT_EQ(baud, 115200) << "detected";
  const ImuListen l = listenImu(*imu, 1.0, *time.clock);
  EXPECT_EQ(l.nearestRateHz, 50);
  EXPECT_NEAR(l.rateHz, 50.0, 5.0);
  ASSERT_EQ(l.frames.size(), 3u) << "acceleration, angular velocity, angle";
  const std::uint64_t gyro = l.frames.at(frame_type::kAngularVelocity);
  EXPECT_NEAR(double(gyro), 50.0, 3.0);
  EXPECT_NEAR(double(l.frames.at(frame_type::kAcceleration)), double(gyro), 1.0);
  EXPECT_EQ(l.parser.checksumErrors, 0u);
  EXPECT_EQ(l.readings.size(), gyro);
}

TEST(ImuSetup, SetRateUnlocksSetsSavesAndChecks) {
  const JumpingClock time;
  auto imu = emulatedImu(50.0, 115200, {}, {}, time.clock);
  ASSERT_TRUE(imu->open(115200).ok());
  const ImuCommandResult r = setImuOutputRate(*imu, 10, *time.clock, 1.0);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.listen.nearestRateHz, 10);
  EXPECT_EQ(imu->rateHz(), 10.0);
  EXPECT_EQ(imu->sensorStats().saves, 1u);
  EXPECT_EQ(imu->sensorStats().refusedWrites, 0u);
}

TEST(ImuSetup, SetRateRefusesAnUnsupportedRateAndSendsNothing) {
  const JumpingClock time;
  auto imu = emulatedImu(50.0, 115200, {}, {}, time.clock);
  ASSERT_TRUE(imu->open(115200).ok());
  const ImuCommandResult r = setImuOutputRate(*imu, 60, *time.clock);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("10, 50, 100 or 200 Hz, got 60"), std::string::npos) << r.error;
  EXPECT_EQ(imu->sensorStats().commands, 0u);
}

// The sensor refuses a register write that is not preceded by an unlock; the command that lost
// its unlock on the link must say the rate did not change.
TEST(ImuSetup, SetRateSaysWhenTheSensorRefusedTheWrite) {
  const JumpingClock time;
  FaultInjectingTransport line(emulatedImu(50.0, 115200, {}, {}, time.clock));
  ASSERT_TRUE(line.open(115200).ok());
  // Without unlock: the sensor ignores the rate and the save.
  const Command rate = outputRateCommand(OutputRate::k10Hz);
  ASSERT_TRUE(line.write(rate).ok());
  auto& imu = static_cast<EmulatedImu&>(line.inner());
  // A read lets the emulator take the bytes at its time.
  std::array<std::uint8_t, 64> buf{};
  line.read(buf, std::chrono::milliseconds(30));
  EXPECT_EQ(imu.sensorStats().refusedWrites, 1u);
  EXPECT_EQ(imu.rateHz(), 50.0);
  // The whole sequence lost on the way: the rate the IMU still sends at is reported.
  line.dropWrites(1);
  const ImuCommandResult r = setImuOutputRate(line, 10, *time.clock, 0.6);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error.find("did not take the rate: it sends at 5"), std::string::npos) << r.error;
  EXPECT_EQ(imu.rateHz(), 50.0);
}

TEST(ImuSetup, SetBaudSwitchesAtTheSaveAndIsDetectedAgain) {
  const JumpingClock time;
  auto imu = emulatedImu(100.0, 115200, {}, {}, time.clock);
  ASSERT_TRUE(imu->open(115200).ok());
  const ImuCommandResult r = setImuBaud(*imu, 9600, *time.clock, 0.3);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.baud, 9600);
  EXPECT_EQ(imu->baud(), 9600) << "the line follows";
  EXPECT_EQ(imu->deviceBaud(), 9600) << "the sensor switched";
  EXPECT_GT(r.listen.frames.at(frame_type::kAngularVelocity), 10u);
}

TEST(ImuSetup, SetBaudSaysWhenTheSensorStayedAtItsRate) {
  const JumpingClock time;
  FaultInjectingTransport line(emulatedImu(100.0, 115200, {}, {}, time.clock));
  ASSERT_TRUE(line.open(115200).ok());
  line.dropWrites(1);
  const ImuCommandResult r = setImuBaud(line, 9600, *time.clock, 0.3);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error.find("still answers at 115200 baud"), std::string::npos) << r.error;
  EXPECT_EQ(r.baud, 115200);
  EXPECT_EQ(line.baud(), 115200) << "left where the IMU still answers";
}

TEST(ImuSetup, BiasGivesBackTheSimulatedBias) {
  const JumpingClock time;
  ImuModel model;
  model.gyroBiasDps = {0.5, -0.3, 0.2};
  model.gyroNoiseDps = 0.05;
  auto imu = emulatedImu(100.0, 115200, model, {}, time.clock);
  ASSERT_TRUE(imu->open(115200).ok());
  const RestResult r = measureRest(*imu, 1.0, *time.clock);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_GT(r.samples, 90);
  // The mean of ~100 readings of noise 0.05 deg/s is within 0.02 (four standard errors) of the
  // bias, plus the frames' resolution of 2000/32768 = 0.061 deg/s per count, half of which is the
  // worst rounding of a single reading and averages out only partly.
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.biasDps[i], model.gyroBiasDps[i], 0.05) << i;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.stdDps[i], 0.05, 0.03) << i;
}

TEST(ImuSetup, BiasIsRefusedWhenTheImuStopsMidMeasurement) {
  FaultInjectingTransport line(emulatedImu(50.0, 115200));
  ASSERT_TRUE(line.open(115200).ok());
  std::thread cut([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    line.setSilent(true);
  });
  const RestResult r = measureRest(line, 1.5, *steadyClock());
  cut.join();
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error.find("the IMU stopped sending"), std::string::npos) << r.error;
}

TEST(ImuSetup, BiasIsRefusedWhenAFingertipMovesTheBall) {
  EmulatedServoBus bus({1, 2}, [] {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
  });
  auto fake = std::make_unique<FakeTransport>("/dev/ttyUSB0");
  bus.attach(*fake);
  ASSERT_TRUE(fake->open(57600).ok());
  dxl::BusClient client(std::move(fake));
  dxl::FingertipServos servos(client, dxl::FingertipCalibration{});
  ASSERT_TRUE(servos.setTorque(true).ok());
  auto imu = emulatedImu(100.0, 115200, {}, [&bus] { return bus.presentTicks(); });
  ASSERT_TRUE(imu->open(115200).ok());
  std::thread move([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    servos.setGoalsMm({4.0, 0.0});
  });
  const RestResult r = measureRest(*imu, 1.5, *steadyClock());
  move.join();
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error.find("the ball moved"), std::string::npos) << r.error;
}

}  // namespace
}  // namespace ballcloth::device::wit
