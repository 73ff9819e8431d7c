// ballcloth-sim survives garbage on both ports and clients that come and go: afterwards the servos
// still answer and the IMU still streams valid frames.
#include <gtest/gtest.h>

#include <chrono>
#include <random>
#include <thread>

#include "device/dynamixel/bus_client.h"
#include "device/transport/open_transport.h"
#include "device/witmotion/frame_parser.h"
#include "sim_process_support.h"

namespace ballcloth::device {
namespace {

using namespace std::chrono_literals;

std::vector<std::uint8_t> randomBytes(std::mt19937& rng, std::size_t n) {
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<std::uint8_t> out(n);
  for (auto& b : out) b = static_cast<std::uint8_t>(byte(rng));
  return out;
}

// Frames parsed from the IMU port over about 0.5 s.
std::uint64_t framesIn(Transport& imu) {
  wit::FrameParser parser;
  std::array<std::uint8_t, 512> buf{};
  const auto until = std::chrono::steady_clock::now() + 500ms;
  while (std::chrono::steady_clock::now() < until) {
    const IoResult r = imu.read(buf, 20ms);
    if (!r.ok()) break;
    parser.feed(std::span<const std::uint8_t>(buf.data(), r.bytes));
  }
  return parser.stats().frames;
}

TEST(BallclothSim, SurvivesGarbageAndReconnectingClients) {
  ballcloth::testing::SimProcess sim({"--imu-rate-hz", "100"});
  ASSERT_TRUE(sim.start()) << sim.error();
  std::mt19937 rng(3);
  for (int round = 0; round < 3; ++round) {
    auto servo = makeTransport(sim.servoLink());
    auto imu = makeTransport(sim.imuLink());
    ASSERT_TRUE(servo->open(57600).ok());
    ASSERT_TRUE(imu->open(115200).ok());
    for (int chunk = 0; chunk < 16; ++chunk) {
      // Garbage laced with the start bytes of both protocols, which makes parsers wait for more.
      auto bytes = randomBytes(rng, 1024);
      for (std::size_t i = 0; i + 4 < bytes.size(); i += 97) {
        bytes[i] = 0xFF, bytes[i + 1] = 0xFF, bytes[i + 2] = 0xFD, bytes[i + 3] = 0x00;
      }
      ASSERT_TRUE(servo->write(bytes).ok());
      bytes[5] = 0xFF, bytes[6] = 0xAA;
      ASSERT_TRUE(imu->write(bytes).ok());
    }
    std::this_thread::sleep_for(150ms);  // longer than a servo's packet timeout
    dxl::BusClient bus(std::move(servo));
    for (std::uint8_t id : {1, 2}) {
      const auto ping = bus.ping(id);
      ASSERT_TRUE(ping.ok()) << ping.status.message;
      EXPECT_EQ(ping.value.modelNumber, 1030);
    }
    EXPECT_GT(framesIn(*imu), 100u);  // 3 frames a set at 100 Hz for 0.5 s: about 150
  }
  EXPECT_TRUE(sim.running()) << sim.output();
  EXPECT_EQ(sim.stop(), 0) << sim.output();
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::symlink_status(sim.servoLink())));
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::symlink_status(sim.imuLink())));
}

TEST(BallclothSim, RefusesBadOptionsWithAMessage) {
  ballcloth::testing::SimProcess sim({"--rolling-efficiency", "0"});
  EXPECT_FALSE(sim.start());
  EXPECT_NE(sim.output().find("rolling-efficiency"), std::string::npos) << sim.output();
}

}  // namespace
}  // namespace ballcloth::device
