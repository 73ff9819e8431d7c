#include "device/simulation/bench_model.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace ballcloth::device {
namespace {

TEST(BenchModel, TheIdealPresetIsTheDefault) {
  EXPECT_EQ(*benchPreset("ideal"), BenchModel{});
  EXPECT_FALSE(validate(BenchModel{}));
  EXPECT_FALSE(benchPreset("nonsense"));
  EXPECT_EQ(benchPresetNames(), (std::vector<std::string>{"ideal", "paper"}));
}

TEST(BenchModel, ThePaperPresetLosesRollAndSpinAndIsValid) {
  const BenchModel b = *benchPreset("paper");
  EXPECT_EQ(b.preset, "paper");
  EXPECT_LT(b.rollEfficiency, 1.0);
  EXPECT_LT(b.spinEfficiency, 1.0);
  EXPECT_FALSE(validate(b)) << *validate(b);
}

TEST(BenchModel, JsonRoundTripKeepsEveryField) {
  BenchModel b = *benchPreset("paper");
  b.a = 78.0;
  b.A = 152.0;
  b.R = 29.5;
  b.gyroBiasDps = {0.1, -0.2, 0.3};
  b.accNoiseG = 0.003;
  b.imuRateHz = 100.0;
  b.preset = "paper+overrides";
  const BenchModel back = benchModelFromJson(toJson(b));
  EXPECT_EQ(back, b);
  // Without a geometry of its own the bench keeps the planner's.
  const BenchModel plain = benchModelFromJson(toJson(BenchModel{}));
  EXPECT_EQ(plain, BenchModel{});
  EXPECT_FALSE(toJson(plain).contains("a"));
  const model::Params planner;
  EXPECT_EQ(benchParams(planner, b).a, 78.0);
  EXPECT_EQ(benchParams(planner, plain).a, planner.a);
}

TEST(BenchModel, JsonOverridesItsBaseAndSaysSo) {
  const BenchModel b =
      benchModelFromJson(nlohmann::json{{"servo_lag_s", 0.05}}, *benchPreset("paper"));
  EXPECT_EQ(b.servoLagS, 0.05);
  EXPECT_EQ(b.spinEfficiency, benchPreset("paper")->spinEfficiency);
  EXPECT_EQ(b.preset, "paper+overrides");
  const BenchModel named = benchModelFromJson(nlohmann::json{{"preset", "paper"}});
  EXPECT_EQ(named, *benchPreset("paper"));
}

std::string refusal(const nlohmann::json& j) {
  try {
    benchModelFromJson(j);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(BenchModel, EachBadValueIsRefusedWithItsName) {
  EXPECT_NE(refusal({{"roll_efficiency", 0.0}}).find("roll efficiency"), std::string::npos);
  EXPECT_NE(refusal({{"roll_efficiency", 1.5}}).find("roll efficiency"), std::string::npos);
  EXPECT_NE(refusal({{"spin_efficiency", -0.1}}).find("spin efficiency"), std::string::npos);
  EXPECT_NE(refusal({{"a", -75.0}}).find("a must be"), std::string::npos);
  EXPECT_NE(refusal({{"A", 0.0}}).find("A must be"), std::string::npos);
  EXPECT_NE(refusal({{"R", -1.0}}).find("R must be"), std::string::npos);
  EXPECT_NE(refusal({{"servo_lag_s", -0.01}}).find("servo lag"), std::string::npos);
  EXPECT_NE(refusal({{"backlash_mm", 6.0}}).find("backlash"), std::string::npos);
  EXPECT_NE(refusal({{"noise_dps", -1.0}}).find("gyro noise"), std::string::npos);
  EXPECT_NE(refusal({{"gyro_bias_dps", {0.0, 0.0, 500.0}}}).find("gyro bias"), std::string::npos);
  EXPECT_NE(refusal({{"acc_noise_g", -0.1}}).find("accelerometer noise"), std::string::npos);
  EXPECT_NE(refusal({{"acc_noise_g", 1.5}}).find("accelerometer noise"), std::string::npos);
  EXPECT_NE(refusal({{"imu_rate_hz", 0.0}}).find("IMU rate"), std::string::npos);
  EXPECT_NE(refusal({{"imu_rate_hz", "fast"}}).find("\"imu_rate_hz\" must be a number"),
            std::string::npos);
  EXPECT_NE(refusal({{"gyro_bias_dps", {1.0, 2.0}}}).find("\"gyro_bias_dps\""), std::string::npos);
  EXPECT_NE(refusal({{"spin", 0.5}}).find("unknown key \"spin\""), std::string::npos);
  EXPECT_NE(refusal({{"preset", "lab"}}).find("unknown preset \"lab\""), std::string::npos);
  EXPECT_NE(refusal({{"preset", 3}}).find("\"preset\" must be a string"), std::string::npos);
  EXPECT_NE(refusal(nlohmann::json::array()).find("JSON object"), std::string::npos);
}

TEST(BenchModel, AFileIsReadOverItsBaseAndErrorsNameTheFile) {
  const auto path = std::filesystem::temp_directory_path() / "ballcloth_bench_model_test.json";
  {
    std::ofstream out(path);
    out << R"({"spin_efficiency": 0.6, "bench_a_typo": 1})";
  }
  try {
    loadBenchModel(path.string());
    ADD_FAILURE() << "accepted an unknown key";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bench_a_typo"), std::string::npos) << e.what();
  }
  {
    std::ofstream out(path);
    out << R"({"spin_efficiency": 0.6})";
  }
  const BenchModel b = loadBenchModel(path.string(), *benchPreset("paper"));
  EXPECT_EQ(b.spinEfficiency, 0.6);
  EXPECT_EQ(b.rollEfficiency, benchPreset("paper")->rollEfficiency);
  std::filesystem::remove(path);
  EXPECT_THROW(loadBenchModel(path.string()), std::runtime_error);
}

}  // namespace
}  // namespace ballcloth::device
