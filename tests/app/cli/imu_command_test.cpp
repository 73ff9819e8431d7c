// ballcloth-cli imu against ballcloth-sim's bench served in-process on its pseudo-terminals
// (tests/support/bench_thread.h): info, set-rate, set-baud, bias and level as a user runs them,
// with the simulator's bias and mounting tilt chosen here (a calibrated model, not data) and given
// back by the measurements, and the refusals: an unsupported rate, a ball moved through the servo
// bus, an IMU that goes away mid-measurement.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <thread>

#include "tests/app/cli/run_cli_support.h"
#include "tests/support/bench_thread.h"

namespace ballcloth::cli {
namespace {

nlohmann::json jsonOf(const CliResult& r) {
  EXPECT_EQ(r.status, 0) << r.err << r.out;
  return nlohmann::json::parse(r.out, nullptr, false);
}

TEST(ImuCommand, InfoReportsTheBaudTheRateAndTheFrames) {
  testing::BenchThread bench("imu-info");
  ASSERT_TRUE(bench.ok()) << bench.error();
  const auto j = jsonOf(runCliCapture({"imu", "--imu-port", bench.imuLink(), "--json", "info"}));
  EXPECT_EQ(j["baud"], 115200);
  EXPECT_EQ(j["nearest_rate_hz"], 50);
  EXPECT_GT(j["frames"]["acceleration"].get<int>(), 40);
  EXPECT_GT(j["frames"]["angular_velocity"].get<int>(), 40);
  EXPECT_GT(j["frames"]["angle"].get<int>(), 40);
  EXPECT_EQ(j["checksum_errors"], 0);

  const CliResult text =
      runCliCapture({"imu", "--imu-port", bench.imuLink(), "--baud", "115200", "info"});
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("nearest setting 50 Hz"), std::string::npos) << text.out;
}

TEST(ImuCommand, SetRateIsTakenAndKept) {
  testing::BenchThread bench("imu-rate");
  ASSERT_TRUE(bench.ok()) << bench.error();
  const auto set =
      jsonOf(runCliCapture({"imu", "--imu-port", bench.imuLink(), "--json", "set-rate", "10"}));
  EXPECT_EQ(set["nearest_rate_hz"], 10);
  const auto info = jsonOf(runCliCapture({"imu", "--imu-port", bench.imuLink(), "--json", "info"}));
  EXPECT_EQ(info["nearest_rate_hz"], 10);

  const CliResult bad = runCliCapture({"imu", "--imu-port", bench.imuLink(), "set-rate", "60"});
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("set-rate HZ must be 10, 50, 100 or 200, got 60"), std::string::npos)
      << bad.err;
}

TEST(ImuCommand, SetBaudMovesTheImuAndTheNextRunFindsIt) {
  testing::BenchThread bench("imu-baud");
  ASSERT_TRUE(bench.ok()) << bench.error();
  const auto set =
      jsonOf(runCliCapture({"imu", "--imu-port", bench.imuLink(), "--json", "set-baud", "9600"}));
  EXPECT_EQ(set["baud"], 9600);
  EXPECT_GT(set["frames"]["angular_velocity"].get<int>(), 20);
  // At the old rate there is only noise now; detection finds the new one.
  const CliResult old =
      runCliCapture({"imu", "--imu-port", bench.imuLink(), "--baud", "115200", "--json", "info"});
  ASSERT_EQ(old.status, 0) << old.err;
  EXPECT_EQ(nlohmann::json::parse(old.out)["frames"].size(), 0u) << old.out;
  const auto info = jsonOf(runCliCapture({"imu", "--imu-port", bench.imuLink(), "--json", "info"}));
  EXPECT_EQ(info["baud"], 9600);

  const CliResult bad = runCliCapture({"imu", "--imu-port", bench.imuLink(), "set-baud", "12345"});
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("set-baud B must be"), std::string::npos) << bad.err;
}

TEST(ImuCommand, BiasGivesBackTheSimulatorsBias) {
  device::BenchOptions options;
  options.imu.gyroBiasDps = {0.5, -0.3, 0.2};
  options.imu.gyroNoiseDps = 0.05;
  options.imuRateHz = 100.0;
  testing::BenchThread bench("imu-bias", options);
  ASSERT_TRUE(bench.ok()) << bench.error();
  const CliResult r =
      runCliCapture({"imu", "--imu-port", bench.imuLink(), "--json", "bias", "--seconds", "2"});
  const auto j = jsonOf(r);
  ASSERT_TRUE(j.contains("bias_dps")) << r.out;
  std::printf("[ figure ] sim bias 0.5,-0.3,0.2 deg/s, noise 0.05 -> measured %s\n", r.out.c_str());
  // ~200 readings: standard error 0.004 deg/s, plus the frames' 0.061 deg/s resolution.
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(j["bias_dps"][i].get<double>(), options.imu.gyroBiasDps[i], 0.03) << i;
    EXPECT_NEAR(j["std_dps"][i].get<double>(), 0.05, 0.03) << i;
  }
  EXPECT_GT(j["samples"].get<int>(), 180);
}

TEST(ImuCommand, LevelGivesBackTheMountingTilt) {
  device::BenchOptions options;
  options.imuMountingTiltDeg = {3.0, -2.0};
  testing::BenchThread bench("imu-level", options);
  ASSERT_TRUE(bench.ok()) << bench.error();
  const CliResult r =
      runCliCapture({"imu", "--imu-port", bench.imuLink(), "--json", "level", "--seconds", "1"});
  const auto j = jsonOf(r);
  std::printf("[ figure ] sim mounting tilt roll 3, pitch -2 deg -> measured %s\n", r.out.c_str());
  // The accelerometer's resolution is 16/32768 g = 0.03 deg of tilt at 1 g.
  EXPECT_NEAR(j["roll_deg"].get<double>(), 3.0, 0.05);
  EXPECT_NEAR(j["pitch_deg"].get<double>(), -2.0, 0.05);
}

TEST(ImuCommand, BiasIsRefusedWhenAFingertipMovesTheBall) {
  testing::BenchThread bench("imu-moved");
  ASSERT_TRUE(bench.ok()) << bench.error();
  const testing::LaterFingertipMove move(bench.servoLink(), std::chrono::milliseconds(500),
                                         {4.0, 0.0});
  ASSERT_EQ(move.error(), "");
  const CliResult r =
      runCliCapture({"imu", "--imu-port", bench.imuLink(), "bias", "--seconds", "2"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("the ball moved during the measurement"), std::string::npos) << r.err;
}

TEST(ImuCommand, BiasIsRefusedWhenTheImuGoesAwayMidMeasurement) {
  testing::BenchThread bench("imu-gone");
  ASSERT_TRUE(bench.ok()) << bench.error();
  std::thread unplug([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    bench.stop();
  });
  const CliResult r = runCliCapture(
      {"imu", "--imu-port", bench.imuLink(), "--baud", "115200", "bias", "--seconds", "2"});
  unplug.join();
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("the IMU stopped sending"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace ballcloth::cli
