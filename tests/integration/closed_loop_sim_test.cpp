// Both feedback loops through the real protocols: ballcloth-cli run --closed-loop and --learn on
// the ports of ballcloth-sim, a simulated bench whose ball rolls at 0.7 of the model (the bench
// model's
// --spin-efficiency, device/simulation/bench_model.h: a calibrated model, not data). The acceptance
// is the in-process one (tests/app/cli/run_command_test.cpp, tests/device/run/
// orbit_learning_loop_test.cpp): the final spin rate within 10 % of the target, and the learned
// final tracking error at most half the open loop's, here with the serial hand's 100 Hz servo loop,
// the emulated servos' profile and Return Delay Time, and the IMU's frames on a pty in between.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <future>
#include <nlohmann/json.hpp>
#include <string>

#include "sim_process_support.h"

namespace ballcloth::device {
namespace {

using ballcloth::testing::CliOutput;
using ballcloth::testing::SimProcess;

const std::vector<std::string> kBench = {"--spin-efficiency", "0.7"};

// ballcloth-cli run on sim's ports with the given plan and feedback flags, recorded under dir;
// stdout only, for the JSON.
CliOutput runOnSim(const SimProcess& sim, const std::string& args,
                   const std::filesystem::path& dir) {
  std::string command = "run --servo-port ";
  command += sim.servoLink();
  command += " --imu-port ";
  command += sim.imuLink();
  command += " ";
  command += args;
  command += " --record-dir ";
  command += dir.string();
  command += " --json";
  return ballcloth::testing::runCliProgram(command, false);
}

TEST(ClosedLoopOnBallclothSim, RaisesTheSpinRateToTheTarget) {
  SimProcess sim(kBench);
  ASSERT_TRUE(sim.start()) << sim.error();
  const auto dir = ballcloth::testing::makeTempDir("closed-loop-sim");
  const ballcloth::testing::PtyStallProbe probe;
  const CliOutput run = runOnSim(sim, "--spin-deg-s 10 --f 0.5 --seconds 30 --closed-loop", dir);
  if (const auto why = ballcloth::testing::machineTookTheLink(run, probe)) GTEST_SKIP() << *why;
  ASSERT_EQ(run.status, 0) << run.out << sim.output();
  const auto live = nlohmann::json::parse(run.out);
  ASSERT_TRUE(live.contains("controller")) << run.out;
  const auto& loop = live.at("controller");
  std::printf(
      "[figure] closed loop through ballcloth-sim (spin efficiency 0.7, 10 deg/s at 0.5 Hz):"
      " final spin %.3f deg/s over the last 5 of %d cycles, C = %.2f mm, f = %.2f Hz, "
      "efficiency %.3f\n",
      live.at("spin_rate_final_deg_s").get<double>(), live.at("cycles").get<int>(),
      loop.at("c_mm").get<double>(), loop.at("f_hz").get<double>(),
      loop.at("efficiency").get<double>());
  EXPECT_EQ(loop.at("kind"), "spin_rate");
  EXPECT_NEAR(live.at("spin_rate_final_deg_s").get<double>(), 10.0, 1.0);
  EXPECT_EQ(loop.at("saturated"), false) << loop.at("message");
  EXPECT_NEAR(loop.at("efficiency").get<double>(), 0.7, 0.1);

  // The replay of the recording reports the same loop.
  const CliOutput replay = ballcloth::testing::runCliProgram(
      "replay " + live.at("session").get<std::string>() + " --json", false);
  ASSERT_EQ(replay.status, 0) << replay.out;
  EXPECT_EQ(nlohmann::json::parse(replay.out).at("controller"), loop);
  std::filesystem::remove_all(dir);
}

// The open and the learned run go side by side, each on a simulator of its own.
TEST(ClosedLoopOnBallclothSim, LearningHalvesTheEllipsesTrackingError) {
  SimProcess openSim(kBench);
  SimProcess learnSim(kBench);
  ASSERT_TRUE(openSim.start()) << openSim.error();
  ASSERT_TRUE(learnSim.start()) << learnSim.error();
  const auto dir = ballcloth::testing::makeTempDir("learn-sim");
  const std::string plan = "--orbit ellipse --param 1 --f 0.5 --seconds 40";
  const ballcloth::testing::PtyStallProbe probe;
  auto open = std::async(std::launch::async, [&] { return runOnSim(openSim, plan, dir / "open"); });
  auto learned = std::async(std::launch::async,
                            [&] { return runOnSim(learnSim, plan + " --learn", dir / "learn"); });
  const CliOutput openRun = open.get();
  const CliOutput learnRun = learned.get();
  for (const CliOutput* run : {&openRun, &learnRun}) {
    if (const auto why = ballcloth::testing::machineTookTheLink(*run, probe)) GTEST_SKIP() << *why;
  }
  ASSERT_EQ(openRun.status, 0) << openRun.out << openSim.output();
  ASSERT_EQ(learnRun.status, 0) << learnRun.out << learnSim.output();
  const auto openJson = nlohmann::json::parse(openRun.out);
  const auto learnJson = nlohmann::json::parse(learnRun.out);
  const double openMm = openJson.at("tracking_error_final_mm").get<double>();
  const double learnMm = learnJson.at("tracking_error_final_mm").get<double>();
  std::printf(
      "[figure] ellipse through ballcloth-sim (spin efficiency 0.7, 0.5 Hz, %d cycles): "
      "final tracking error open %.3f mm, learned %.3f mm\n",
      learnJson.at("cycles").get<int>(), openMm, learnMm);
  ASSERT_TRUE(learnJson.contains("controller")) << learnRun.out;
  EXPECT_EQ(learnJson.at("controller").at("kind"), "orbit_learning");
  EXPECT_FALSE(openJson.contains("controller"));
  EXPECT_LE(learnMm, 0.5 * openMm);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ballcloth::device
