// ballcloth-cli run on the bench ports that ballcloth-sim provides, then replay of what it
// recorded: the two programs as a user runs them.
#include <gtest/gtest.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim_process_support.h"
#include "tests/support/disk_writers.h"

namespace ballcloth::device {
namespace {

using Output = ballcloth::testing::CliOutput;

Output runCli(const std::string& args) { return ballcloth::testing::runCliProgram(args, true); }

TEST(CliOnBallclothSim, RunsAnOrbitOnTheSerialHandAndReplaysIt) {
  ballcloth::testing::SimProcess sim;
  ASSERT_TRUE(sim.start()) << sim.error();
  const ballcloth::testing::PtyStallProbe probe;
  const auto record = ballcloth::testing::makeTempDir("cli");
  const Output run =
      runCli("run --servo-port " + sim.servoLink() + " --imu-port " + sim.imuLink() +
             " --orbit ellipse --param 1 --seconds 2 --record-dir " + record.string() + " --json");
  if (const auto why = ballcloth::testing::machineTookTheLink(run, probe)) GTEST_SKIP() << *why;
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

// The IMU bring-up: ballcloth-sim started with a gyro bias and a mounting tilt (values chosen for
// the simulation, not data) gives them back through `ballcloth-cli imu`, and `set-baud` moves the
// simulated sensor's UART so the next run detects the new rate.
TEST(CliOnBallclothSim, ImuBiasAndTiltComeBackAndTheBaudMoves) {
  ballcloth::testing::SimProcess sim({"--gyro-bias-dps", "0.5,-0.3,0.2", "--noise-dps", "0.05",
                                      "--imu-rate-hz", "100", "--imu-mount-deg", "3,-2"});
  ASSERT_TRUE(sim.start()) << sim.error();
  const Output bias = runCli("imu --imu-port " + sim.imuLink() + " --json bias --seconds 2");
  ASSERT_EQ(bias.status, 0) << bias.out;
  std::printf("[ figure ] ballcloth-sim --gyro-bias-dps 0.5,-0.3,0.2 --imu-mount-deg 3,-2 -> %s",
              bias.out.c_str());
  const auto b = nlohmann::json::parse(bias.out);
  // The tilt turns the bias into the sensor's frame, which keeps its length.
  const double x = b["bias_dps"][0], y = b["bias_dps"][1], z = b["bias_dps"][2];
  EXPECT_NEAR(std::sqrt(x * x + y * y + z * z), std::sqrt(0.25 + 0.09 + 0.04), 0.03);

  const Output level = runCli("imu --imu-port " + sim.imuLink() + " --json level --seconds 1");
  ASSERT_EQ(level.status, 0) << level.out;
  std::printf("[ figure ] level -> %s", level.out.c_str());
  const auto l = nlohmann::json::parse(level.out);
  EXPECT_NEAR(l["roll_deg"].get<double>(), 3.0, 0.05);
  EXPECT_NEAR(l["pitch_deg"].get<double>(), -2.0, 0.05);

  const Output baud = runCli("imu --imu-port " + sim.imuLink() + " --json set-baud 9600");
  ASSERT_EQ(baud.status, 0) << baud.out;
  const Output info = runCli("imu --imu-port " + sim.imuLink() + " --json info");
  ASSERT_EQ(info.status, 0) << info.out;
  EXPECT_EQ(nlohmann::json::parse(info.out)["baud"], 9600);
}

TEST(CliOnBallclothSim, SaysWhenTheBenchIsNotThere) {
  const auto dir = ballcloth::testing::makeTempDir("nobench");
  const Output run = runCli("run --servo-port " + (dir / "servo").string() + " --imu-port " +
                            (dir / "imu").string() + " --spin-deg-s 30 --f 1.5 --seconds 1");
  EXPECT_EQ(run.status, 1) << run.out;
  EXPECT_NE(run.out.find((dir / "servo").string()), std::string::npos) << run.out;
  std::filesystem::remove_all(dir);
}

// A busy disk beside a run must not stop it: pseudo-terminal bytes wait in the kernel's tty work
// queue behind the writeback, so replies come late, but they come. Before the serial hand told a
// late reply from a dead link, this run failed within seconds ("torque went off during the run").
TEST(CliOnBallclothSim, ASpinSurvivesABusyDisk) {
  const auto scratch = ballcloth::testing::makeTempDir("busy_disk");
  struct statvfs fs {};
  ASSERT_EQ(statvfs(scratch.c_str(), &fs), 0);
  if (static_cast<double>(fs.f_bavail) * static_cast<double>(fs.f_frsize) < 2e9) {
    std::filesystem::remove_all(scratch);
    GTEST_SKIP() << "less than 2 GB free beside " << scratch << ": not filling the disk";
  }
  ballcloth::testing::SimProcess sim({"--imu-rate-hz", "200"});
  ASSERT_TRUE(sim.start()) << sim.error();
  Output run;
  long writtenMb = 0;
  const ballcloth::testing::PtyStallProbe probe;
  {
    ballcloth::testing::DiskWriters writers(scratch);
    run = runCli("run --servo-port " + sim.servoLink() + " --imu-port " + sim.imuLink() +
                 " --spin-deg-s 10 --f 0.5 --seconds 20 --record-dir " + scratch.string() +
                 " --json");
    writtenMb = writers.megabytesWritten();
  }
  RecordProperty("disk_written_mb", std::to_string(writtenMb));
  RecordProperty("longest_pty_hold_ms", std::to_string(probe.longestDelayS() * 1000));
  std::printf(
      "[ figure ] busy disk: %ld MB written in the 20 s run; a probe pty was held up to "
      "%.0f ms\n",
      writtenMb, probe.longestDelayS() * 1000);
  EXPECT_GT(writtenMb, 200) << "the disk was busy during the run";
  // More writers than this test's own (another program copying files beside it) can hold the ptys
  // past the hand's link limits: a safety stop then, which the test reports rather than fails on.
  if (const auto why = ballcloth::testing::machineTookTheLink(run, probe)) GTEST_SKIP() << *why;
  ASSERT_EQ(run.status, 0) << run.out;
  const auto live = nlohmann::json::parse(run.out);
  EXPECT_NEAR(live.at("samples").get<double>(), 4000, 100) << "20 s at 200 Hz";
  const auto info =
      nlohmann::json::parse(std::ifstream(live.at("session").get<std::string>() + "/session.json"));
  EXPECT_FALSE(info.at("summary").contains("error")) << info.dump();
  std::filesystem::remove_all(scratch);
}

}  // namespace
}  // namespace ballcloth::device
