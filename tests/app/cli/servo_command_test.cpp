// ballcloth-cli servo in-process against ballcloth-sim's bench on a pty: the table, ID and baud
// changes verified at the new value, an EEPROM write refused with torque on, limits, reboot.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_cli_support.h"
#include "tests/support/bench_in_process.h"

namespace ballcloth::cli {
namespace {

using testing::BenchInProcess;

class ServoCommandTest : public ::testing::Test {
 protected:
  CliResult servo(std::vector<std::string> args, const std::string& id = "1",
                  const std::string& baud = "57600") {
    std::vector<std::string> all{"servo", "--servo-port", bench_.servoLink(), "--id", id, "--baud",
                                 baud};
    all.insert(all.end(), args.begin(), args.end());
    return runCliCapture(all);
  }
  BenchInProcess bench_{{1, 2}};
};

// Where people type them: servo's own options after the subcommand.
TEST_F(ServoCommandTest, TakesItsOptionsAfterTheSubcommand) {
  ASSERT_TRUE(bench_.ok()) << bench_.error();
  const CliResult r = runCliCapture({"servo", "table", "--servo-port", bench_.servoLink(), "--id",
                                     "2", "--baud", "57600", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out, nullptr, false);
  EXPECT_EQ(j["id"], 2) << r.out;
}

TEST_F(ServoCommandTest, TableShowsNamesUnitsAndRawValues) {
  ASSERT_TRUE(bench_.ok()) << bench_.error();
  const CliResult r = servo({"table"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Baud Rate"), std::string::npos);
  EXPECT_NE(r.out.find("57600 baud"), std::string::npos);
  EXPECT_NE(r.out.find("Return Delay Time       EEPROM     500 us"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Torque Enable           RAM"), std::string::npos);
  const CliResult j = servo({"table", "--json"});
  const auto table = nlohmann::json::parse(j.out);
  bool sawLimit = false;
  for (const auto& f : table.at("fields")) {
    if (f["name"] == "Max Position Limit") {
      sawLimit = true;
      EXPECT_EQ(f["raw"], 4095);
      EXPECT_EQ(f["area"], "EEPROM");
      EXPECT_EQ(f["unit"], "deg");
    }
  }
  EXPECT_TRUE(sawLimit);
}

TEST_F(ServoCommandTest, SetIdIsVerifiedAtTheNewId) {
  ASSERT_TRUE(bench_.ok()) << bench_.error();
  const CliResult r = servo({"set-id", "7", "--json"});
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["new_id"], 7);
  EXPECT_NE(j["verified"].get<std::string>().find("answers at ID 7"), std::string::npos);
  EXPECT_EQ(servo({"table"}, "7").status, 0);
  EXPECT_NE(servo({"table"}, "1").status, 0);
}

TEST_F(ServoCommandTest, SetBaudIsVerifiedAtTheNewBaud) {
  ASSERT_TRUE(bench_.ok()) << bench_.error();
  const CliResult r = servo({"set-baud", "1000000"}, "2");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("servo 2 answers at 1000000 baud"), std::string::npos) << r.out;
  EXPECT_EQ(servo({"table"}, "2", "1000000").status, 0);
  EXPECT_NE(servo({"table"}, "2", "57600").status, 0);
}

TEST_F(ServoCommandTest, EepromWritesAreRefusedWithTorqueOnAndSayHowToTurnItOff) {
  ASSERT_TRUE(bench_.ok()) << bench_.error();
  ASSERT_EQ(servo({"torque", "on"}).status, 0);
  const CliResult r = servo({"limits", "100", "4000"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("torque on"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("torque off`"), std::string::npos) << r.err;
  ASSERT_EQ(servo({"torque", "off"}).status, 0);
  const CliResult ok = servo({"limits", "100", "4000", "--json"});
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_EQ(nlohmann::json::parse(ok.out)["max_ticks"], 4000);
}

TEST_F(ServoCommandTest, RebootBringsTheServoBack) {
  ASSERT_TRUE(bench_.ok()) << bench_.error();
  const CliResult r = servo({"reboot"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("back after the reboot"), std::string::npos);
}

TEST_F(ServoCommandTest, BadValuesNameTheOption) {
  const CliResult limits = servo({"limits", "100", "5000"});
  EXPECT_EQ(limits.status, 2);
  EXPECT_NE(limits.err.find("MAX"), std::string::npos) << limits.err;
  const CliResult id = servo({"set-id", "300"});
  EXPECT_EQ(id.status, 2);
  EXPECT_NE(id.err.find("N"), std::string::npos) << id.err;
  const CliResult missing = servo({"table"}, "9");
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.err.find("scan"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace ballcloth::cli
