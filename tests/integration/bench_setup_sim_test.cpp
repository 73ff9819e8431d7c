// Bench bring-up as a person does it, through the built programs: ballcloth-sim with servos left at
// another ID and baud (or two on one ID), found by `ballcloth-cli scan` over all seven bauds, then
// given the IDs and baud ballcloth expects with `ballcloth-cli servo`. The scan's wall time is
// printed as a figure, not checked.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "sim_process_support.h"

namespace ballcloth::device {
namespace {

using Output = ballcloth::testing::CliOutput;

Output runCli(const std::string& args) { return ballcloth::testing::runCliProgram(args, false); }

TEST(BenchSetupOnBallclothSim, ScansAllSevenBaudsAndSetsTheServosUp) {
  ballcloth::testing::SimProcess sim({"--servo-ids", "3,4", "--servo-baud", "115200"});
  ASSERT_TRUE(sim.start()) << sim.error();
  const std::string port = " --servo-port " + sim.servoLink();

  const auto start = std::chrono::steady_clock::now();
  const Output scan = runCli("scan" + port + " --json");
  const double wallS = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(scan.status, 0) << scan.out;
  const auto found = nlohmann::json::parse(scan.out);
  EXPECT_EQ(found.at("bauds_tried").size(), 7u);
  ASSERT_EQ(found.at("servos").size(), 2u);
  EXPECT_EQ(found["servos"][0]["id"], 3);
  EXPECT_EQ(found["servos"][1]["id"], 4);
  EXPECT_EQ(found["servos"][0]["baud"], 115200);
  std::printf("[ figure ] scan of all 7 bauds up to ID 252 on ballcloth-sim: %.2f s wall "
              "(%.2f s inside the scan)\n",
              wallS, found.at("elapsed_s").get<double>());

  for (const auto& [from, to] : {std::pair{"3", "1"}, std::pair{"4", "2"}}) {
    const Output set = runCli("servo" + port + " --baud 115200 --id " + from + " set-id " + to + " --json");
    ASSERT_EQ(set.status, 0) << set.out;
    EXPECT_EQ(nlohmann::json::parse(set.out).at("ok"), true);
    const Output baud = runCli("servo" + port + " --baud 115200 --id " + to + " set-baud 57600 --json");
    ASSERT_EQ(baud.status, 0) << baud.out;
  }
  const Output again = runCli("scan" + port + " --baud 57600,115200 --max-id 10 --json");
  ASSERT_EQ(again.status, 0) << again.out;
  const auto now = nlohmann::json::parse(again.out);
  ASSERT_EQ(now.at("servos").size(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(now["servos"][i]["id"], i + 1);
    EXPECT_EQ(now["servos"][i]["baud"], 57600);
  }
}

TEST(BenchSetupOnBallclothSim, ReportsTwoServosOnOneId) {
  ballcloth::testing::SimProcess sim({"--servo-ids", "1,1,2"});
  ASSERT_TRUE(sim.start()) << sim.error();
  const Output scan = runCli("scan --servo-port " + sim.servoLink() + " --baud 57600 --max-id 10");
  EXPECT_EQ(scan.status, 1);
  EXPECT_NE(scan.out.find("collision at 57600 baud"), std::string::npos) << scan.out;
}

TEST(BenchSetupOnBallclothSim, RefusesAnEepromWriteWithTorqueOn) {
  ballcloth::testing::SimProcess sim;
  ASSERT_TRUE(sim.start()) << sim.error();
  const std::string servo = "servo --servo-port " + sim.servoLink() + " --id 2 ";
  ASSERT_EQ(runCli(servo + "torque on").status, 0);
  const Output refused = runCli(servo + "set-id 9 --json");
  EXPECT_EQ(refused.status, 1);
  const auto j = nlohmann::json::parse(refused.out);
  EXPECT_NE(j.at("error").get<std::string>().find("torque on"), std::string::npos) << refused.out;
}

TEST(BenchSetupOnBallclothSim, RejectsBadServoOptionsByName) {
  ballcloth::testing::SimProcess bad({"--servo-baud", "12345"});
  EXPECT_FALSE(bad.start());
  EXPECT_NE(bad.output().find("--servo-baud"), std::string::npos) << bad.output();
}

}  // namespace
}  // namespace ballcloth::device
