// The built ballcloth-cli and its parts loaded on demand (app/cli/on_demand/): what a start loads,
// read from the dynamic loader's own account (LD_DEBUG=files), the fitting part giving the same
// answer as the model linked into this test, and a program whose parts are missing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/child_process_pool.h"
#include "tests/app/cli/run_cli_support.h"

namespace ballcloth::cli {
namespace {

namespace fs = std::filesystem;

ChildResult runProgram(const std::string& program, std::vector<std::string> args,
                       bool traceLoads = false) {
  std::vector<std::string> argv = {"/usr/bin/env"};
  if (traceLoads) argv.emplace_back("LD_DEBUG=files");
  argv.push_back(program);
  argv.insert(argv.end(), args.begin(), args.end());
  ChildResult result;
  runChildProcesses({{argv}}, 1, [&](std::size_t, const ChildResult& r) {
    result = r;
    return true;
  });
  return result;
}

// The shared objects the loader mapped, from its LD_DEBUG=files lines ("file=NAME [0]; ...").
std::set<std::string> loadedFiles(const std::string& trace) {
  std::set<std::string> files;
  std::istringstream in(trace);
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t at = line.find("file=");
    if (at == std::string::npos) continue;
    const std::size_t end = line.find_first_of(" [;", at + 5);
    files.insert(fs::path(line.substr(at + 5, end - at - 5)).filename().string());
  }
  return files;
}

std::string joined(const std::set<std::string>& files) {
  std::string s;
  for (const std::string& f : files) s += f + " ";
  return s;
}

bool loadsAny(const std::set<std::string>& files, const std::vector<std::string>& names) {
  for (const std::string& f : files) {
    for (const std::string& n : names) {
      if (f.find(n) != std::string::npos) return true;
    }
  }
  return false;
}

// The libraries that only some commands need: fitting, plotting, physics.
const std::vector<std::string> kHeavy = {"ceres",
                                         "glog",
                                         "gflags",
                                         "cholmod",
                                         "lapack",
                                         "plplot",
                                         "cairo",
                                         "freetype",
                                         "mujoco",
                                         "ballcloth-cli-fit",
                                         "ballcloth-cli-plot"};

TEST(OnDemandParts, TheLightCommandsLoadNoneOfTheHeavyLibraries) {
  const std::vector<std::vector<std::string>> light = {
      {"--version"},
      {"equilibrium", "--z1", "1", "--z2", "-1", "--json"},
      {"plan-rotation", "--k", "0.72", "--json"},
      {"ports", "--json"},
      {"imu", "--help"}};
  for (const auto& args : light) {
    const ChildResult r = runProgram(BALLCLOTH_CLI_PATH, args, true);
    EXPECT_EQ(r.exitStatus, 0) << args[0] << ": "
                               << r.err.substr(r.err.size() > 2000 ? r.err.size() - 2000 : 0);
    const std::set<std::string> files = loadedFiles(r.err);
    EXPECT_FALSE(files.empty()) << "LD_DEBUG=files printed nothing";
    EXPECT_FALSE(loadsAny(files, kHeavy)) << args[0] << " loads " << joined(files);
    if (args[0] == "--version") {
      std::printf("[ figure ] ballcloth-cli --version loads %zu shared objects: %s\n", files.size(),
                  joined(files).c_str());
    }
  }
}

TEST(OnDemandParts, FitLoadsTheFittingPartAndAnswersAsTheModelDoes) {
  const ChildResult r = runProgram(BALLCLOTH_CLI_PATH, {"fit", "--json"}, true);
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  const std::set<std::string> files = loadedFiles(r.err);
  EXPECT_TRUE(files.count("ballcloth-cli-fit.so")) << joined(files);
  EXPECT_TRUE(loadsAny(files, {"glog"})) << joined(files);
  EXPECT_FALSE(loadsAny(files, {"plplot", "ballcloth-cli-plot"})) << joined(files);
  // This test links model/linear_map.cpp itself: the part's answer is the model's, to the digit.
  const CliResult inProcess = runCliCapture({"fit", "--json"});
  ASSERT_EQ(inProcess.status, 0) << inProcess.err;
  const ChildResult quiet = runProgram(BALLCLOTH_CLI_PATH, {"fit", "--json"});
  std::string programOut = quiet.out;
  std::string testOut = inProcess.out;
  // The fit's own duration differs between two runs; everything else must not.
  const auto withoutSeconds = [](std::string s) {
    const std::size_t at = s.find("\"seconds\"");
    if (at != std::string::npos) s.erase(at, s.find_first_of(",}\n", at) - at);
    return s;
  };
  EXPECT_EQ(withoutSeconds(programOut), withoutSeconds(testOut));
}

TEST(OnDemandParts, AMissingPartIsTheErrorOfTheCommandThatNeedsIt) {
  const fs::path dir = fs::temp_directory_path() / ("ballcloth-parts-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path alone = dir / "ballcloth-cli";
  fs::copy_file(BALLCLOTH_CLI_PATH, alone);
  const ChildResult version = runProgram(alone.string(), {"--version"});
  EXPECT_EQ(version.exitStatus, 0) << version.err;
  EXPECT_EQ(runProgram(alone.string(), {"equilibrium", "--z1", "0", "--z2", "0"}).exitStatus, 0);
  const ChildResult fit = runProgram(alone.string(), {"fit"});
  EXPECT_EQ(fit.exitStatus, 1) << fit.out;
  EXPECT_NE(fit.err.find("cannot load its fit part ballcloth-cli-fit.so"), std::string::npos)
      << fit.err;
  EXPECT_NE(fit.err.find((dir / "ballcloth-cli-fit.so").string()), std::string::npos) << fit.err;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ballcloth::cli
