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

// An expected ID that does not answer sends the scan round again with a wider window, and the
// output says so: each retry and what it found, the ID still missing, exit status 1.
TEST(ScanCommand, SaysWhenItRetriedAndWhichExpectedIdIsMissing) {
  BenchInProcess bench({1, 2});
  ASSERT_TRUE(bench.ok()) << bench.error();
  const std::vector<std::string> args = {
      "scan", "--servo-port", bench.servoLink(), "--baud",    "57600", "--max-id",
      "10",   "--expect-ids", "1,2,9",           "--retries", "1"};
  const CliResult text = runCliCapture(args);
  EXPECT_EQ(text.status, 1) << text.out;
  EXPECT_NE(text.out.find("pinged 57600 baud again with a "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("(an expected ID was missing): nothing new"), std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("expected but not found: ID 9"), std::string::npos) << text.out;
  std::vector<std::string> json = args;
  json.push_back("--json");
  const CliResult j = runCliCapture(json);
  const auto r = nlohmann::json::parse(j.out);
  EXPECT_EQ(r["ok"], false);
  EXPECT_EQ(r["servos"].size(), 2u);
  ASSERT_EQ(r["retries"].size(), 1u);
  EXPECT_EQ(r["retries"][0]["baud"], 57600);
  EXPECT_EQ(r["retries"][0]["reason"], "expected_ids");
  EXPECT_GT(r["retries"][0]["window_ms"].get<int>(), 250);
  EXPECT_TRUE(r["retries"][0]["found_ids"].empty());
  EXPECT_EQ(r["missing_ids"], (nlohmann::json{9}));

  // Expected and found: no retry, and the scan is a success.
  const CliResult found =
      runCliCapture({"scan", "--servo-port", bench.servoLink(), "--baud", "57600", "--max-id", "10",
                     "--expect-ids", "1,2", "--json"});
  EXPECT_EQ(found.status, 0) << found.out;
  EXPECT_TRUE(nlohmann::json::parse(found.out)["retries"].empty());
}

TEST(ScanCommand, RefusesABaudTheServosCannotHave) {
  const CliResult r = runCliCapture({"scan", "--servo-port", "/dev/null", "--baud", "12345"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--baud"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace ballcloth::cli
