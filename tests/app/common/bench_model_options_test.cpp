#include "app/common/bench_model_options.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace ballcloth::app {
namespace {

using device::BenchModel;

// Parses args (without the program name) into the options, as a program's CLI11 app would.
BenchModelCliOptions parsed(std::vector<std::string> args) {
  CLI::App app;
  BenchModelCliOptions o;
  addBenchModelOptions(app, o);
  std::vector<const char*> argv = {"test"};
  for (const auto& a : args) argv.push_back(a.c_str());
  app.parse(static_cast<int>(argv.size()), argv.data());
  return o;
}

BenchModel resolved(std::vector<std::string> args) { return resolveBenchModel(parsed(args)); }

std::string refusal(std::vector<std::string> args) {
  try {
    resolved(args);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(BenchModelOptions, NothingGivenIsTheIdealBench) { EXPECT_EQ(resolved({}), BenchModel{}); }

TEST(BenchModelOptions, PresetThenFileThenSingleFlags) {
  const auto path = std::filesystem::temp_directory_path() / "ballcloth_bench_options_test.json";
  {
    std::ofstream out(path);
    out << R"({"spin_efficiency": 0.6, "servo_lag_s": 0.05})";
  }
  const BenchModel paper = *device::benchPreset("paper");
  const BenchModel b = resolved({"--bench-model", path.string(), "--bench-preset", "paper",
                                 "--servo-lag-s", "0.01", "--bench-a", "78"});
  std::filesystem::remove(path);
  EXPECT_EQ(b.rollEfficiency, paper.rollEfficiency);  // the preset
  EXPECT_EQ(b.spinEfficiency, 0.6);                   // the file over the preset
  EXPECT_EQ(b.servoLagS, 0.01);                       // the flag over the file
  EXPECT_EQ(b.a, 78.0);
  EXPECT_FALSE(b.A);
  EXPECT_EQ(b.preset, "paper+overrides");
  EXPECT_EQ(resolved({"--bench-preset", "paper"}), paper);
}

TEST(BenchModelOptions, RollingEfficiencyIsTheOldNameOfSpinEfficiency) {
  EXPECT_EQ(resolved({"--rolling-efficiency", "0.7"}).spinEfficiency, 0.7);
  EXPECT_EQ(resolved({"--spin-efficiency", "0.7"}), resolved({"--rolling-efficiency", "0.7"}));
}

TEST(BenchModelOptions, EverySingleFlagReachesItsField) {
  const BenchModel b = resolved({"--roll-efficiency", "0.9", "--bench-A", "152", "--bench-R", "29",
                                 "--backlash-mm", "0.1", "--noise-dps", "0.4", "--gyro-bias-dps",
                                 "0.1,-0.2,0.3", "--acc-noise-g", "0.004", "--imu-rate-hz", "100"});
  EXPECT_EQ(b.rollEfficiency, 0.9);
  EXPECT_EQ(b.A, 152.0);
  EXPECT_EQ(b.R, 29.0);
  EXPECT_EQ(b.backlashMm, 0.1);
  EXPECT_EQ(b.gyroNoiseDps, 0.4);
  EXPECT_EQ(b.gyroBiasDps, Eigen::Vector3d(0.1, -0.2, 0.3));
  EXPECT_EQ(b.accNoiseG, 0.004);
  EXPECT_EQ(b.imuRateHz, 100.0);
  EXPECT_EQ(b.preset, "ideal+overrides");
}

TEST(BenchModelOptions, BadValuesAreRefusedNamingTheOption) {
  EXPECT_NE(refusal({"--bench-preset", "lab"}).find("--bench-preset"), std::string::npos);
  EXPECT_NE(refusal({"--spin-efficiency", "0"}).find("--spin-efficiency"), std::string::npos);
  EXPECT_NE(refusal({"--roll-efficiency", "1.2"}).find("--roll-efficiency"), std::string::npos);
  EXPECT_NE(refusal({"--bench-a", "-1"}).find("--bench-a"), std::string::npos);
  EXPECT_NE(refusal({"--bench-A", "0"}).find("--bench-A"), std::string::npos);
  EXPECT_NE(refusal({"--bench-R", "-3"}).find("--bench-R"), std::string::npos);
  EXPECT_NE(refusal({"--servo-lag-s", "-0.1"}).find("--servo-lag-s"), std::string::npos);
  EXPECT_NE(refusal({"--backlash-mm", "-0.1"}).find("--backlash-mm"), std::string::npos);
  EXPECT_NE(refusal({"--noise-dps", "-1"}).find("--noise-dps"), std::string::npos);
  EXPECT_NE(refusal({"--gyro-bias-dps", "0,0,1000"}).find("--gyro-bias-dps"), std::string::npos);
  EXPECT_NE(refusal({"--acc-noise-g", "-0.01"}).find("--acc-noise-g"), std::string::npos);
  EXPECT_NE(refusal({"--acc-noise-g", "2"}).find("--acc-noise-g"), std::string::npos);
  EXPECT_NE(refusal({"--imu-rate-hz", "0"}).find("--imu-rate-hz"), std::string::npos);
  EXPECT_NE(refusal({"--bench-model", "/nonexistent/bench.json"}).find("--bench-model"),
            std::string::npos);
  EXPECT_THROW(parsed({"--gyro-bias-dps", "1,2"}), CLI::ParseError);
}

TEST(BenchModelOptions, ArgumentsHandTheSameBenchToAChild) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{},
        {"--bench-preset", "paper"},
        {"--bench-preset", "paper", "--spin-efficiency", "0.123456789", "--bench-a", "78",
         "--gyro-bias-dps", "0.1,0,-0.3"},
        {"--servo-lag-s", "0.03", "--acc-noise-g", "0.002", "--imu-rate-hz", "200"}}) {
    const BenchModel b = resolved(args);
    EXPECT_EQ(resolved(benchModelArguments(b)), b);
  }
}

// The bench hand is the real bench: a bench-model flag is refused for it, none is fine.
TEST(BenchModelOptions, TheBenchHandRefusesABenchModelAndNamesTheOptions) {
  const BenchModelResolve none = resolveBenchModelFor(parsed({}), false);
  EXPECT_EQ(none.error, "");
  EXPECT_EQ(none.model, BenchModel{});
  const BenchModelResolve paper = resolveBenchModelFor(parsed({"--bench-preset", "paper"}), false);
  EXPECT_NE(paper.error.find("--bench-preset"), std::string::npos) << paper.error;
  EXPECT_NE(paper.error.find("simulated hand"), std::string::npos) << paper.error;
  const BenchModelResolve simulated =
      resolveBenchModelFor(parsed({"--bench-preset", "paper"}), true);
  EXPECT_EQ(simulated.error, "");
  EXPECT_EQ(simulated.model.preset, "paper");
  const BenchModelResolve bad = resolveBenchModelFor(parsed({"--spin-efficiency", "1.5"}), true);
  EXPECT_NE(bad.error.find("--spin-efficiency"), std::string::npos) << bad.error;
}

}  // namespace
}  // namespace ballcloth::app
