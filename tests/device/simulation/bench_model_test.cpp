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
  EXPECT_EQ(benchPresetNames(), (std::vector<std::string>{"ideal", "paper", "physics"}));
}

TEST(BenchModel, ThePaperPresetLosesRollAndSpinAndIsValid) {
  const BenchModel b = *benchPreset("paper");
  EXPECT_EQ(b.preset, "paper");
  EXPECT_LT(b.rollEfficiency, 1.0);
  EXPECT_LT(b.spinEfficiency, 1.0);
  EXPECT_FALSE(validate(b)) << *validate(b);
}

TEST(BenchModel, ThePhysicsPresetIsThePhysicsPlantAtItsDefaults) {
  const BenchModel b = *benchPreset("physics");
  EXPECT_EQ(b.preset, "physics");
  EXPECT_EQ(b.plant, PlantKind::kPhysics);
  EXPECT_EQ(b.physics, PhysicsSettings{});
  EXPECT_EQ(b.rollEfficiency, 1.0);
  EXPECT_EQ(b.spinEfficiency, 1.0);
  EXPECT_FALSE(validate(b)) << *validate(b);
  EXPECT_EQ(BenchModel{}.plant, PlantKind::kQuasiStatic);
}

TEST(BenchModel, ThePhysicsPlantRefusesEfficienciesButTakesServosAndImu) {
  BenchModel b = *benchPreset("physics");
  b.spinEfficiency = 0.55;
  ASSERT_TRUE(validate(b));
  EXPECT_NE(validate(b)->find("physics bench takes no spin efficiency"), std::string::npos)
      << *validate(b);
  b.spinEfficiency = 1.0;
  b.rollEfficiency = 0.9;
  ASSERT_TRUE(validate(b));
  EXPECT_NE(validate(b)->find("roll efficiency"), std::string::npos) << *validate(b);
  b.rollEfficiency = 1.0;
  b.servoLagS = 0.04;
  b.backlashMm = 0.05;
  b.gyroNoiseDps = 0.3;
  b.imuRateHz = 100.0;
  EXPECT_FALSE(validate(b));
  // A physics setting out of range is named.
  b.physics.timestepS = 0.1;
  ASSERT_TRUE(validate(b));
  EXPECT_NE(validate(b)->find("timestep"), std::string::npos) << *validate(b);
}

TEST(BenchModel, JsonRoundTripKeepsThePlantAndItsSettings) {
  BenchModel b = *benchPreset("physics");
  b.physics.latticeDivisions = 5;
  b.physics.slidingFriction = 0.5;
  b.servoLagS = 0.02;
  b.preset = "physics+overrides";
  const nlohmann::json j = toJson(b);
  EXPECT_EQ(j.at("plant"), "physics");
  EXPECT_EQ(j.at("physics").at("lattice_divisions"), 5);
  EXPECT_EQ(benchModelFromJson(j), b);
  // The preset's name brings the plant; a key changes a setting and says so.
  const BenchModel named = benchModelFromJson(nlohmann::json{{"preset", "physics"}});
  EXPECT_EQ(named, *benchPreset("physics"));
  const BenchModel changed =
      benchModelFromJson(nlohmann::json{{"physics", {{"timestep_s", 0.0005}}}}, named);
  EXPECT_EQ(changed.physics.timestepS, 0.0005);
  EXPECT_EQ(changed.preset, "physics+overrides");
  // The quasi-static bench writes neither key, as before.
  EXPECT_FALSE(toJson(BenchModel{}).contains("plant"));
  EXPECT_FALSE(toJson(BenchModel{}).contains("physics"));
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
  EXPECT_NE(refusal({{"plant", "mujoco"}}).find("\"plant\""), std::string::npos);
  EXPECT_NE(refusal({{"physics", {{"timestep_s", "fast"}}}}).find("timestep_s"), std::string::npos);
  EXPECT_NE(refusal({{"physics", {{"wind", 1}}}}).find("wind"), std::string::npos);
  EXPECT_NE(refusal({{"preset", "physics"}, {"spin_efficiency", 0.5}}).find("spin efficiency"),
            std::string::npos);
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
