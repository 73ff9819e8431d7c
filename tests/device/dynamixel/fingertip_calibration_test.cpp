#include "device/dynamixel/fingertip_calibration.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <numbers>

namespace ballcloth::device::dxl {
namespace {

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("ballcloth_calib_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

TEST(FingerCalibration, DefaultsOfHardwareMd) {
  const FingerCalibration f;
  EXPECT_EQ(f.zeroTicks, 2048);
  EXPECT_EQ(f.sign, 1);
  EXPECT_DOUBLE_EQ(f.mmPerTick, 2.0 * std::numbers::pi * 10.0 / 4096.0);
  EXPECT_DOUBLE_EQ(f.toMm(2048), 0.0);
  EXPECT_NEAR(f.toMm(2048 + 4096 / 4), 2.0 * std::numbers::pi * 10.0 / 4, 1e-12);  // quarter turn
}

TEST(FingerCalibration, TicksAndMmAreInverseToWithinHalfATick) {
  FingerCalibration f;
  f.sign = -1;
  f.zeroTicks = 1500;
  for (double z = -20.0; z <= 20.0; z += 0.37) {
    EXPECT_NEAR(f.toMm(f.toTicks(z)), z, 0.5 * f.mmPerTick + 1e-12) << z;
  }
}

TEST(FingertipCalibration, JsonRoundTripKeepsEveryValue) {
  FingertipCalibration c;
  c.fingers[0] = {3, 1999, -1, 0.0153};
  c.fingers[1] = {4, 2100, 1, 0.0149};
  const CalibrationLoad back = parseCalibrationJson(toJson(c));
  ASSERT_TRUE(back.calibration) << back.error;
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back.calibration->fingers[i].servoId, c.fingers[i].servoId);
    EXPECT_EQ(back.calibration->fingers[i].zeroTicks, c.fingers[i].zeroTicks);
    EXPECT_EQ(back.calibration->fingers[i].sign, c.fingers[i].sign);
    EXPECT_DOUBLE_EQ(back.calibration->fingers[i].mmPerTick, c.fingers[i].mmPerTick);
  }
}

TEST(FingertipCalibration, DamagedInputIsRefusedWithAClearReason) {
  const std::string good = toJson(FingertipCalibration{});
  struct Case {
    std::string text;
    std::string reason;
  };
  auto replace = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  const Case cases[] = {
      {good.substr(0, good.size() / 2), "not valid JSON"},
      {"", "not valid JSON"},
      {"[1, 2]", "top level must be a JSON object"},
      {replace("ballcloth-fingertip-calibration", "something-else"), "not a fingertip calibration"},
      {replace("\"version\": 1", "\"version\": 7"), "unsupported calibration version"},
      {replace("\"sign\": 1", "\"sign\": 2"), "fingers[0].sign must be 1 or -1"},
      {replace("\"zero_ticks\": 2048", "\"zero_ticks\": 5000"),
       "fingers[0].zero_ticks must be 0..4095"},
      {replace("\"zero_ticks\": 2048", "\"zero_ticks\": \"2048\""),
       "fingers[0].zero_ticks must be an integer"},
      {replace("\"servo_id\": 2", "\"servo_id\": 1"), "both fingers use servo id 1"},
      {replace("\"servo_id\": 1", "\"id\": 1"), "fingers[0].servo_id is missing"},
  };
  for (const Case& c : cases) {
    const CalibrationLoad load = parseCalibrationJson(c.text);
    EXPECT_FALSE(load.calibration) << c.text;
    EXPECT_NE(load.error.find(c.reason), std::string::npos) << load.error << "\n for: " << c.text;
    // The same problem as data, for a front end that words it itself.
    EXPECT_NE(load.problem.code, CalibrationProblemCode::kNone) << c.text;
    EXPECT_EQ(describe(load.problem), load.error) << c.text;
  }
  std::string negative = good;
  const std::string key = "\"mm_per_tick\": ";
  const auto at = negative.find(key) + key.size();
  negative.insert(at, "-");
  const CalibrationLoad load = parseCalibrationJson(negative);
  EXPECT_FALSE(load.calibration);
  EXPECT_NE(load.error.find("fingers[0].mm_per_tick must be a positive number"), std::string::npos)
      << load.error;
  EXPECT_EQ(load.problem.code, CalibrationProblemCode::kOutOfRange);
  EXPECT_EQ(load.problem.finger, 1);
  EXPECT_EQ(load.problem.field, "mm_per_tick");
  EXPECT_LT(load.problem.value, 0.0);
}

TEST(FingertipCalibration, SaveAndLoadFile) {
  const std::string path = tempPath("ok.json");
  FingertipCalibration c;
  c.fingers[1].zeroTicks = 2222;
  ASSERT_EQ(saveCalibration(path, c), "");
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  const CalibrationLoad load = loadCalibration(path);
  ASSERT_TRUE(load.calibration) << load.error;
  EXPECT_EQ(load.calibration->fingers[1].zeroTicks, 2222);
  std::filesystem::remove(path);
}

TEST(FingertipCalibration, DamagedOrMissingFileNamesThePath) {
  const std::string path = tempPath("bad.json");
  std::ofstream(path) << "{\"format\": \"ballcloth-fingertip-calibration\", \"vers";
  const CalibrationLoad damaged = loadCalibration(path);
  EXPECT_FALSE(damaged.calibration);
  EXPECT_NE(damaged.error.find(path), std::string::npos);
  EXPECT_NE(damaged.error.find("damaged"), std::string::npos);
  std::filesystem::remove(path);
  const CalibrationLoad missing = loadCalibration(path);
  EXPECT_NE(missing.error.find("missing or not readable"), std::string::npos);
}

TEST(FingertipCalibration, InvalidCalibrationIsNotSaved) {
  FingertipCalibration c;
  c.fingers[0].mmPerTick = 0.0;
  const std::string path = tempPath("never.json");
  EXPECT_NE(saveCalibration(path, c).find("not saving an invalid calibration"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_NE(saveCalibration("/nonexistent-dir/x.json", FingertipCalibration{}).find("cannot write"),
            std::string::npos);
}

}  // namespace
}  // namespace ballcloth::device::dxl
