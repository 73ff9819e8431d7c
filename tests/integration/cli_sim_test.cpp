// ballcloth-cli run on the bench ports that ballcloth-sim provides, then replay of what it recorded:
// the two programs as a user runs them.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "sim_process_support.h"

namespace ballcloth::device {
namespace {

struct Output {
  int status = -1;
  std::string out;
};

Output runCli(const std::string& args) {
  Output o;
  FILE* pipe = popen((std::string(BALLCLOTH_CLI_PATH) + " " + args + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return o;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) o.out.append(buf.data(), n);
  const int raw = pclose(pipe);
  o.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return o;
}

TEST(CliOnBallclothSim, RunsAnOrbitOnTheSerialHandAndReplaysIt) {
  ballcloth::testing::SimProcess sim;
  ASSERT_TRUE(sim.start()) << sim.error();
  const auto record = ballcloth::testing::makeTempDir("cli");
  const Output run = runCli("run --servo-port " + sim.servoLink() + " --imu-port " + sim.imuLink() +
                            " --orbit ellipse --param 1 --seconds 2 --record-dir " + record.string() +
                            " --json");
  ASSERT_EQ(run.status, 0) << run.out;
  const auto live = nlohmann::json::parse(run.out);
  EXPECT_NEAR(live.at("samples").get<double>(), 100, 6) << "2 s at ballcloth-sim's 50 Hz";
  EXPECT_LT(live.at("tracking_error_mm").get<double>(), 3.0);
  const std::string session = live.at("session").get<std::string>();
  ASSERT_FALSE(session.empty());

  const Output replay = runCli("replay " + session + " --json");
  ASSERT_EQ(replay.status, 0) << replay.out;
  const auto replayed = nlohmann::json::parse(replay.out);
  EXPECT_EQ(replayed.at("samples"), live.at("samples"));
  EXPECT_NEAR(replayed.at("tracking_error_mm").get<double>(),
              live.at("tracking_error_mm").get<double>(), 1e-3);
  std::filesystem::remove_all(record);
}

TEST(CliOnBallclothSim, SaysWhenTheBenchIsNotThere) {
  const auto dir = ballcloth::testing::makeTempDir("nobench");
  const Output run = runCli("run --servo-port " + (dir / "servo").string() + " --imu-port " +
                            (dir / "imu").string() + " --spin-deg-s 30 --f 1.5 --seconds 1");
  EXPECT_EQ(run.status, 1) << run.out;
  EXPECT_NE(run.out.find((dir / "servo").string()), std::string::npos) << run.out;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ballcloth::device
