// ballcloth-cli scan in-process against ballcloth-sim's bench on a pty: servos found at another
// baud, nothing at any baud, two servos on one ID.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/support/bench_in_process.h"
#include "run_cli_support.h"

namespace ballcloth::cli {
namespace {

using testing::BenchInProcess;

TEST(ScanCommand, FindsServosAtWhateverBaudTheyHave) {
  BenchInProcess bench({3, 1}, 1000000);
  ASSERT_TRUE(bench.ok()) << bench.error();
  const CliResult r = runCliCapture(
      {"scan", "--servo-port", bench.servoLink(), "--baud", "57600,1000000", "--max-id", "5", "--json"});
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.at("servos").size(), 2u);
  EXPECT_EQ(j["servos"][0]["id"], 1);
  EXPECT_EQ(j["servos"][1]["id"], 3);
  EXPECT_EQ(j["servos"][0]["model"], "XM430-W210");
  EXPECT_EQ(j["servos"][0]["model_number"], 1030);
  EXPECT_EQ(j["servos"][0]["firmware"], 38);
  EXPECT_EQ(j["servos"][0]["baud"], 1000000);
  EXPECT_EQ(j["bauds_tried"], (nlohmann::json{57600, 1000000}));
  EXPECT_TRUE(j["collisions"].empty());
}

TEST(ScanCommand, SaysPlainlyWhenNothingAnsweredAndWhichBaudsItTried) {
  BenchInProcess bench({1, 2}, 4500000);
  ASSERT_TRUE(bench.ok()) << bench.error();
  const CliResult r =
      runCliCapture({"scan", "--servo-port", bench.servoLink(), "--baud", "57600,115200,9600", "--max-id", "3"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("no servo answered at any baud (tried 57600, 115200, 9600)"), std::string::npos)
      << r.out;
}

TEST(ScanCommand, ReportsTwoServosOnOneIdAndWhatToDo) {
  BenchInProcess bench({1, 1, 2});
  ASSERT_TRUE(bench.ok()) << bench.error();
  const CliResult text =
      runCliCapture({"scan", "--servo-port", bench.servoLink(), "--baud", "57600", "--max-id", "3"});
  EXPECT_EQ(text.status, 1);
  EXPECT_NE(text.out.find("collision at 57600 baud: 2 status packets for ID 1"), std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("connect one servo at a time"), std::string::npos);
  const CliResult json = runCliCapture(
      {"scan", "--servo-port", bench.servoLink(), "--baud", "57600", "--max-id", "3", "--json"});
  const auto j = nlohmann::json::parse(json.out);
  ASSERT_EQ(j.at("collisions").size(), 1u);
  EXPECT_EQ(j["collisions"][0]["id"], 1);
  EXPECT_EQ(j["ok"], false);
}

TEST(ScanCommand, RefusesABaudTheServosCannotHave) {
  const CliResult r = runCliCapture({"scan", "--servo-port", "/dev/null", "--baud", "12345"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--baud"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace ballcloth::cli
