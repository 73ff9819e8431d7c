// ballcloth-cli identify on sessions that ballcloth-cli run --excite recorded on the simulated
// hand, and run --identified with the model it saved.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/app/cli/run_cli_support.h"

namespace ballcloth::cli {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("ballcloth-identify-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

// Runs the CLI and returns the session folder its JSON summary names.
fs::path recordRun(std::vector<std::string> args, const fs::path& dir) {
  args.insert(args.end(), {"--time-scale", "0", "--record-dir", dir.string(), "--json"});
  const CliResult run = runCliCapture(args);
  EXPECT_EQ(run.status, 0) << run.err;
  if (run.status != 0) return {};
  return nlohmann::json::parse(run.out)["session"].get<std::string>();
}

TEST(IdentifyCommand, AnExcitationRunIdentifiesWithTheDocumentedJsonShapeAndSaves) {
  const fs::path dir = freshDir("excite");
  const fs::path session =
      recordRun({"run", "--simulated", "--excite", "--seconds", "16", "--noise-dps", "0.2"}, dir);
  ASSERT_FALSE(session.empty());
  const fs::path out = dir / "identified.json";
  const CliResult id =
      runCliCapture({"identify", session.string(), "--json", "--out", out.string()});
  ASSERT_EQ(id.status, 0) << id.err;
  const auto j = nlohmann::json::parse(id.out);
  for (const char* key :
       {"k", "B", "k_model", "gain_ratio", "spin_efficiency", "lag_s", "gyro_bias_dps",
        "residual_mm", "samples", "std_error", "slip_indicator"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["format"], "ballcloth-identified-model");
  EXPECT_EQ(j["version"], 1);
  ASSERT_TRUE(j["B"].is_array());
  EXPECT_EQ(j["B"].size(), 2u);
  EXPECT_EQ(j["B"][0].size(), 2u);
  EXPECT_EQ(j["gyro_bias_dps"].size(), 3u);
  EXPECT_EQ(j["samples"], 801);  // 50 Hz over 16 s
  for (const char* key : {"k", "B_column_deg", "spin_efficiency", "lag_s", "gyro_bias_dps"}) {
    EXPECT_TRUE(j["std_error"].contains(key)) << key;
  }
  // The simulated bench is the planner's model here: the gain is the planner's.
  EXPECT_NEAR(j["gain_ratio"].get<double>(), 1.0, 0.03);
  EXPECT_NEAR(j["k"].get<double>() / j["k_model"].get<double>(), j["gain_ratio"].get<double>(),
              1e-12);
  EXPECT_NEAR(j["spin_efficiency"].get<double>(), 1.0, 0.05);
  // No slip on the planner's model: the gyro's path is the kinematic one.
  EXPECT_NEAR(j["slip_indicator"].get<double>(), 1.0, 0.02);

  // The saved file is the printed object.
  std::ifstream in(out);
  ASSERT_TRUE(in);
  EXPECT_EQ(nlohmann::json::parse(in), j);

  // And the text form names each figure with its standard error.
  const CliResult text = runCliCapture({"identify", session.string()});
  ASSERT_EQ(text.status, 0) << text.err;
  for (const char* word :
       {"k (effective)", "spin efficiency", "servo lag", "gyro bias", "slip indicator", "+-"}) {
    EXPECT_NE(text.out.find(word), std::string::npos) << word << "\n" << text.out;
  }

  // run --identified takes it; a damaged file is refused naming the field.
  const fs::path spin =
      recordRun({"run", "--simulated", "--seconds", "4", "--identified", out.string()}, dir);
  EXPECT_FALSE(spin.empty());
  nlohmann::json bad = j;
  bad.erase("spin_efficiency");
  const fs::path badFile = dir / "bad.json";
  std::ofstream(badFile) << bad.dump();
  const CliResult refused = runCliCapture({"run", "--simulated", "--seconds", "4", "--time-scale",
                                           "0", "--identified", badFile.string()});
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("spin_efficiency: missing"), std::string::npos) << refused.err;
  fs::remove_all(dir);
}

TEST(IdentifyCommand, RefusesAShortSessionAndAFingerThatNeverMoved) {
  const fs::path dir = freshDir("refuse");
  const fs::path shortRun = recordRun({"run", "--simulated", "--excite", "--seconds", "3"}, dir);
  ASSERT_FALSE(shortRun.empty());
  CliResult id = runCliCapture({"identify", shortRun.string(), "--json"});
  EXPECT_EQ(id.status, 1);
  EXPECT_EQ(nlohmann::json::parse(id.out)["ok"], false);
  EXPECT_NE(id.err.find("too few to identify"), std::string::npos) << id.err;

  // A line orbit along y moves z1 and z2 together: the columns cannot be told apart.
  const fs::path line = recordRun({"run", "--simulated", "--orbit", "line", "--param", "1.5707963",
                                   "--amplitude", "6", "--seconds", "12"},
                                  dir);
  ASSERT_FALSE(line.empty());
  id = runCliCapture({"identify", line.string()});
  EXPECT_EQ(id.status, 1);
  EXPECT_NE(id.err.find("moved together"), std::string::npos) << id.err;

  id = runCliCapture({"identify", (dir / "no-such-session").string()});
  EXPECT_EQ(id.status, 1);
  fs::remove_all(dir);
}

TEST(IdentifyCommand, ExciteExcludesTheOtherPlans) {
  const CliResult r =
      runCliCapture({"run", "--simulated", "--excite", "--spin-deg-s", "10", "--seconds", "1"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("choose the plan"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace ballcloth::cli
