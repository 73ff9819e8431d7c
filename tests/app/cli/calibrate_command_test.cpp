// ballcloth-cli calibrate against ballcloth-sim's servo bus served in-process on its pty
// (tests/support/bench_thread.h): jog by a distance and the ticks it lands on, zero written and
// merged into an existing file, the direction check with and without the operator's answers, and
// the refusals (bad answers, a damaged file).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "device/dynamixel/fingertip_calibration.h"
#include "device/dynamixel/fingertip_zeroing.h"
#include "tests/app/cli/run_cli_support.h"
#include "tests/support/bench_thread.h"

namespace ballcloth::cli {
namespace {

namespace fs = std::filesystem;

nlohmann::json jsonOf(const CliResult& r) {
  EXPECT_EQ(r.status, 0) << r.err << r.out;
  return nlohmann::json::parse(r.out, nullptr, false);
}

// The ticks a move of mm makes at the default 10 mm pinion radius (2 pi 10 / 4096 mm per tick).
int ticksFor(double mm) {
  return static_cast<int>(std::lround(mm / device::dxl::mmPerTickForPinionRadius(10.0)));
}

TEST(CalibrateCommand, JogMovesByTheDistanceFromWhereTheFingertipStands) {
  testing::BenchThread bench("cal-jog");
  ASSERT_TRUE(bench.ok()) << bench.error();
  const auto a = jsonOf(
      runCliCapture({"calibrate", "--servo-port", bench.servoLink(), "--json", "jog", "1", "0.1"}));
  EXPECT_EQ(a["from_ticks"], 2048);
  EXPECT_EQ(a["goal_ticks"], 2048 + ticksFor(0.1));
  EXPECT_NEAR(a["present_ticks"].get<int>(), 2048 + ticksFor(0.1), 2);
  const auto b = jsonOf(
      runCliCapture({"calibrate", "--servo-port", bench.servoLink(), "--json", "jog", "1", "1"}));
  EXPECT_EQ(b["from_ticks"], a["present_ticks"]);
  EXPECT_EQ(b["goal_ticks"].get<int>(), a["present_ticks"].get<int>() + ticksFor(1.0));

  const CliResult far =
      runCliCapture({"calibrate", "--servo-port", bench.servoLink(), "jog", "2", "25"});
  EXPECT_EQ(far.status, 2);
  EXPECT_NE(far.err.find("jog MM must be at most 10 mm"), std::string::npos) << far.err;
  const CliResult finger =
      runCliCapture({"calibrate", "--servo-port", bench.servoLink(), "jog", "3", "1"});
  EXPECT_EQ(finger.status, 2);
  EXPECT_NE(finger.err.find("FINGER"), std::string::npos) << finger.err;
}

TEST(CalibrateCommand, ZeroRecordsThePresentTicksAndKeepsTheRestOfTheFile) {
  testing::BenchThread bench("cal-zero");
  ASSERT_TRUE(bench.ok()) << bench.error();
  const fs::path file = bench.dir() / "calibration.json";
  device::dxl::FingertipCalibration before;
  before.fingers[1].sign = -1;
  before.fingers[0].mmPerTick = before.fingers[1].mmPerTick =
      device::dxl::mmPerTickForPinionRadius(12.0);
  ASSERT_EQ(device::dxl::saveCalibration(file.string(), before), "");
  // Finger 2 has sign -1: "up 0.5 mm" is fewer ticks.
  const auto jog = jsonOf(runCliCapture({"calibrate", "--servo-port", bench.servoLink(), "--out",
                                         file.string(), "--json", "jog", "2", "0.5"}));
  const auto zero = jsonOf(runCliCapture(
      {"calibrate", "--servo-port", bench.servoLink(), "--out", file.string(), "--json", "zero"}));
  EXPECT_EQ(zero["zero_ticks"][1], jog["present_ticks"]);
  EXPECT_LT(zero["zero_ticks"][1].get<int>(), 2048);
  EXPECT_EQ(zero["zero_ticks"][0], 2048);
  const auto after = device::dxl::loadCalibration(file.string());
  ASSERT_TRUE(after.calibration) << after.error;
  EXPECT_EQ(after.calibration->fingers[1].zeroTicks, jog["present_ticks"].get<int>());
  EXPECT_EQ(after.calibration->fingers[1].sign, -1);
  EXPECT_DOUBLE_EQ(after.calibration->fingers[0].mmPerTick, before.fingers[0].mmPerTick);
}

TEST(CalibrateCommand, CheckDirectionReportsTheTicksAndWritesTheConfirmedSigns) {
  testing::BenchThread bench("cal-dir");
  ASSERT_TRUE(bench.ok()) << bench.error();
  const fs::path file = bench.dir() / "calibration.json";
  const auto look = jsonOf(runCliCapture({"calibrate", "--servo-port", bench.servoLink(), "--out",
                                          file.string(), "--json", "check-direction"}));
  ASSERT_EQ(look["fingers"].size(), 2u);
  for (int i = 0; i < 2; ++i)
    EXPECT_NEAR(look["fingers"][i]["moved_ticks"].get<int>(), ticksFor(2.0), 2);
  EXPECT_EQ(look["written"], false);
  EXPECT_FALSE(fs::exists(file)) << "nothing to write without the operator's answers";

  const auto confirmed = jsonOf(runCliCapture(
      {"calibrate", "--servo-port", bench.servoLink(), "--out", file.string(), "--pinion-radius-mm",
       "9.5", "--json", "check-direction", "--confirm", "up,down"}));
  EXPECT_EQ(confirmed["written"], true);
  const auto c = device::dxl::loadCalibration(file.string());
  ASSERT_TRUE(c.calibration) << c.error;
  EXPECT_EQ(c.calibration->fingers[0].sign, 1);
  EXPECT_EQ(c.calibration->fingers[1].sign, -1);
  EXPECT_NEAR(device::dxl::pinionRadiusForMmPerTick(c.calibration->fingers[0].mmPerTick), 9.5,
              1e-12);

  const CliResult bad =
      runCliCapture({"calibrate", "--servo-port", bench.servoLink(), "--out", file.string(),
                     "check-direction", "--confirm", "up,sideways"});
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--confirm takes up or down"), std::string::npos) << bad.err;
}

TEST(CalibrateCommand, RefusesADamagedFileAndLeavesItAlone) {
  testing::BenchThread bench("cal-damaged");
  ASSERT_TRUE(bench.ok()) << bench.error();
  const fs::path file = bench.dir() / "calibration.json";
  std::ofstream(file) << "{\"format\": \"ballcloth-fingertip-calibration\", \"version\": 1, \"fing";
  const CliResult r = runCliCapture(
      {"calibrate", "--servo-port", bench.servoLink(), "--out", file.string(), "zero"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(file.string()), std::string::npos) << r.err;
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "{\"format\": \"ballcloth-fingertip-calibration\", \"version\": 1, \"fing");
}

}  // namespace
}  // namespace ballcloth::cli
