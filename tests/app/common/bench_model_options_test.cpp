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

TEST(BenchModelOptions, ThePhysicsPresetTakesItsSettingsAndServoAndImuFlags) {
  const BenchModel b = resolved({"--bench-preset",
                                 "physics",
                                 "--physics-lattice-divisions",
                                 "5",
                                 "--physics-timestep-s",
                                 "0.0005",
                                 "--physics-solver-iterations",
                                 "60",
                                 "--physics-sliding-friction",
                                 "0.5",
                                 "--physics-torsional-friction-mm",
                                 "0.6",
                                 "--physics-cloth-mass-kg",
                                 "0.004",
                                 "--physics-node-damping-ns-per-m",
                                 "0.001",
                                 "--servo-lag-s",
                                 "0.04",
                                 "--noise-dps",
                                 "0.3"});
  EXPECT_EQ(b.plant, device::PlantKind::kPhysics);
  EXPECT_EQ(b.physics.latticeDivisions, 5);
  EXPECT_EQ(b.physics.timestepS, 0.0005);
  EXPECT_EQ(b.physics.solverIterations, 60);
  EXPECT_EQ(b.physics.slidingFriction, 0.5);
  EXPECT_EQ(b.physics.torsionalFrictionMm, 0.6);
  EXPECT_EQ(b.physics.clothMassKg, 0.004);
  EXPECT_EQ(b.physics.nodeDampingNsPerM, 0.001);
  EXPECT_EQ(b.servoLagS, 0.04);
  EXPECT_EQ(b.gyroNoiseDps, 0.3);
  EXPECT_EQ(b.preset, "physics+overrides");
  // The same bench again from its arguments (what a sweep hands its children).
  std::vector<std::string> args = benchModelArguments(b);
  EXPECT_EQ(resolved(args), b);
  EXPECT_EQ(resolved({"--bench-preset", "physics"}), *device::benchPreset("physics"));
  // Every setting has its flag, so a file's settings reach a child too.
  const auto path = std::filesystem::temp_directory_path() / "ballcloth_physics_options_test.json";
  {
    std::ofstream out(path);
    out << R"({"preset": "physics", "physics": {"member_shells": 3, "solver_tolerance": 1e-8}})";
  }
  const BenchModel fromFile = resolved({"--bench-model", path.string()});
  std::filesystem::remove(path);
  EXPECT_EQ(fromFile.physics.memberShells, 3);
  EXPECT_EQ(resolved(benchModelArguments(fromFile)).physics, fromFile.physics);
}

TEST(BenchModelOptions, ThePhysicsBenchRefusesEfficienciesAndBadSettingsByName) {
  EXPECT_NE(refusal({"--bench-preset", "physics", "--spin-efficiency", "0.5"})
                .find("physics bench takes no spin efficiency"),
            std::string::npos);
  EXPECT_NE(
      refusal({"--bench-preset", "physics", "--roll-efficiency", "0.9"}).find("roll efficiency"),
      std::string::npos);
  EXPECT_NE(refusal({"--bench-preset", "physics", "--physics-timestep-s", "0.1"})
                .find("--physics-timestep-s"),
            std::string::npos);
  EXPECT_NE(refusal({"--bench-preset", "physics", "--physics-lattice-divisions", "5.5"})
                .find("whole number"),
            std::string::npos);
  // Physics settings on a quasi-static bench would do nothing: refused.
  EXPECT_NE(refusal({"--physics-timestep-s", "0.0005"}).find("--bench-preset physics"),
            std::string::npos);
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
