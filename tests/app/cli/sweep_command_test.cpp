// ballcloth-cli sweep, as the built program: the sweep spawns its own executable for every run,
// so it is tested as a process (the refusals before any run also in-process).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli/child_process_pool.h"
#include "device/run/sweep_failure.h"
#include "device/run/sweep_table.h"
#include "tests/app/cli/run_cli_support.h"

namespace ballcloth::cli {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("ballcloth-sweep-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

ChildResult runProgram(std::vector<std::string> args) {
  args.insert(args.begin(), BALLCLOTH_CLI_PATH);
  ChildResult result;
  runChildProcesses({{args}}, 1, [&](std::size_t, const ChildResult& r) {
    result = r;
    return true;
  });
  return result;
}

std::string fileText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// On the ideal bench the simulation is the planner's own model, so each run's dead-reckoned circle
// and spin land on the plan: radius within 3 % of C, spin within 3 % of the target. What differs:
// the plan inverts the fitted linear map while the simulated ball sits on the exact equilibrium,
// so the circle comes out about 1 % small, and for small C the spin goes as C^2 (about 2 % short);
// measured 0.989-0.994 (radius) and 0.978-0.985 (spin, from 1 deg/s up). The simulated gyro
// reports on the WitMotion's step (2000/32768 deg/s per reading), and on the ideal bench no noise
// dithers its rounding, so the measured spin also carries a rounding error of a few thousandths of
// a deg/s, which only the smallest target feels: allowed 0.005 deg/s (measured +0.0034 at 0.06).
TEST(SweepCommand, SimulatedSweepWritesTheTableThePlotsAndTheJson) {
  const fs::path dir = freshDir("ideal");
  const ChildResult r =
      runProgram({"sweep", "--simulated", "--spin-deg-s", "0.06,1,10", "--repeats", "2", "--cycles",
                  "2", "--out", dir.string(), "--json"});
  ASSERT_TRUE(r.succeeded()) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("rows") && j.contains("csv") && j.contains("plots") &&
              j.contains("seconds"))
      << j.dump();
  EXPECT_EQ(j.size(), 4U);
  EXPECT_EQ(j["rows"].size(), 6U);
  EXPECT_EQ(j["csv"], (dir / "sweep.csv").string());
  EXPECT_GT(j["seconds"].get<double>(), 0.0);
  ASSERT_EQ(j["plots"].size(), 4U);
  for (const auto& p : j["plots"]) EXPECT_TRUE(fs::exists(p.get<std::string>())) << p;
  for (const char* name :
       {"sweep_radius.png", "sweep_spin.png", "sweep_radius.svg", "sweep_spin.svg"}) {
    EXPECT_TRUE(fs::exists(dir / name)) << name;
  }

  const std::string csvText = fileText(dir / "sweep.csv");
  EXPECT_EQ(csvText.substr(0, csvText.find('\n')),
            "target_deg_s,repeat,closed_loop,f_hz,radius_mm,radius_planned_mm,spin_deg_s,"
            "spin_planned_deg_s,radius_true_mm,spin_true_deg_s,session");
  const device::SweepCsv csv = device::parseSweepCsv(csvText);
  ASSERT_TRUE(csv.ok) << csv.error;
  ASSERT_EQ(csv.rows.size(), 6U);
  for (const device::SweepRow& row : csv.rows) {
    SCOPED_TRACE(row.targetDegPerS);
    EXPECT_FALSE(row.closedLoop);
    EXPECT_DOUBLE_EQ(row.fHz, 0.5);
    EXPECT_NEAR(row.radiusMm / row.radiusPlannedMm, 1.0, 0.03);
    EXPECT_NEAR(row.spinDegPerS, row.spinPlannedDegPerS,
                std::max(0.03 * row.spinPlannedDegPerS, 0.005));
    EXPECT_NEAR(row.spinPlannedDegPerS, row.targetDegPerS, 1e-9);
    // The simulated hand's truth: the ideal bench's ball does what the gyro says it does, to the
    // gyro's resolution (2000/32768 deg/s a reading, which a noiseless sensor rounds the same way
    // every time: 0.005 deg/s at the smallest target).
    ASSERT_TRUE(row.radiusTrueMm && row.spinTrueDegPerS);
    EXPECT_NEAR(*row.radiusTrueMm / row.radiusMm, 1.0, 0.03);
    EXPECT_NEAR(*row.spinTrueDegPerS, row.spinDegPerS, std::max(0.02 * row.spinDegPerS, 0.005));
    EXPECT_TRUE(fs::exists(fs::path(row.session) / "samples.csv")) << row.session;
  }
  EXPECT_EQ(csv.rows[0].repeat, 1);
  EXPECT_EQ(csv.rows[1].repeat, 2);
  EXPECT_DOUBLE_EQ(csv.rows[5].targetDegPerS, 10.0);
  fs::remove_all(dir);
}

// A target the travel cannot take at f runs at the lowest f that fits; a second sweep into the
// same folder merges into its table.
TEST(SweepCommand, UnreachableTargetRaisesFAndASecondSweepMerges) {
  const fs::path dir = freshDir("merge");
  ChildResult r = runProgram({"sweep", "--simulated", "--spin-deg-s", "2", "--repeats", "1",
                              "--cycles", "1", "--out", dir.string()});
  ASSERT_TRUE(r.succeeded()) << r.err;
  r = runProgram({"sweep", "--simulated", "--spin-deg-s", "40", "--repeats", "1", "--cycles", "1",
                  "--out", dir.string(), "--json"});
  ASSERT_TRUE(r.succeeded()) << r.err;
  const device::SweepCsv csv = device::readSweepCsv(dir / "sweep.csv");
  ASSERT_TRUE(csv.ok) << csv.error;
  ASSERT_EQ(csv.rows.size(), 2U);
  EXPECT_DOUBLE_EQ(csv.rows[0].targetDegPerS, 2.0);
  EXPECT_DOUBLE_EQ(csv.rows[0].fHz, 0.5);
  EXPECT_DOUBLE_EQ(csv.rows[1].targetDegPerS, 40.0);
  EXPECT_GT(csv.rows[1].fHz, 0.5);
  EXPECT_NEAR(csv.rows[1].spinPlannedDegPerS, 40.0, 1e-9);
  // At the raised f the circle (C = 12.4 mm) lies beyond the ~10 mm where the linear map holds,
  // so the run falls short of the plan (measured 0.69 of it): the table shows that, it is not
  // hidden by a tolerance here. The spin is signed: it turned the ball the way the plan asks, by
  // well over half the plan and clearly less than all of it.
  EXPECT_GT(csv.rows[1].radiusPlannedMm, 10.0);
  const double reached = csv.rows[1].spinDegPerS / csv.rows[1].spinPlannedDegPerS;
  EXPECT_GT(reached, 0.5);
  EXPECT_LT(reached, 0.9);
  fs::remove_all(dir);
}

// A run that fails names its target and repeat; the runs that finished stay in the table.
TEST(SweepCommand, AFailingRunIsNamedAndTheFinishedRowsAreKept) {
  const fs::path dir = freshDir("fail");
  // The record folder of the second repeat of 1 deg/s is a file, so that run cannot record.
  fs::create_directories(dir / "runs");
  std::ofstream(dir / "runs" / "w1-open-2") << "not a folder\n";
  const ChildResult r = runProgram({"sweep", "--simulated", "--spin-deg-s", "1", "--repeats", "2",
                                    "--cycles", "1", "--parallel", "1", "--out", dir.string()});
  EXPECT_EQ(r.exitStatus, 1);
  EXPECT_NE(r.err.find("target 1 deg/s, repeat 2 (open loop): the run exited with status 1"),
            std::string::npos)
      << r.err;
  const device::SweepCsv csv = device::readSweepCsv(dir / "sweep.csv");
  ASSERT_TRUE(csv.ok) << csv.error;
  ASSERT_EQ(csv.rows.size(), 1U);
  EXPECT_EQ(csv.rows[0].repeat, 1);

  // With --json the failure is data: which run, and the run's own failure as it reported it.
  const ChildResult j =
      runProgram({"sweep", "--simulated", "--spin-deg-s", "1", "--repeats", "2", "--cycles", "1",
                  "--parallel", "1", "--out", dir.string(), "--json"});
  EXPECT_EQ(j.exitStatus, 1);
  const auto out = nlohmann::json::parse(j.out, nullptr, false);
  ASSERT_TRUE(out.is_object()) << j.out;
  const auto failure = device::sweepFailureFromJson(out["failure"]);
  ASSERT_TRUE(failure) << j.out;
  EXPECT_EQ(failure->code, device::SweepFailureCode::kRunFailed);
  EXPECT_EQ(failure->targetDegPerS, 1.0);
  EXPECT_EQ(failure->repeat, 2);
  EXPECT_FALSE(failure->closedLoop);
  EXPECT_EQ(failure->exitStatus, 1);
  ASSERT_TRUE(failure->run);
  EXPECT_EQ(failure->run->code, device::RunFailureCode::kRecording);
  EXPECT_NE(failure->run->detail.find("w1-open-2"), std::string::npos) << failure->run->detail;
  EXPECT_EQ(out["error"], failure->message);
  fs::remove_all(dir);
}

TEST(SweepCommand, BadOptionsAreRefusedNamingTheOption) {
  const fs::path dir = freshDir("bad");
  const auto refused = [&](std::vector<std::string> args, const std::string& option) {
    args.insert(args.begin(), "sweep");
    const CliResult r = runCliCapture(args);
    EXPECT_EQ(r.status, 2) << option;
    EXPECT_NE(r.err.find(option), std::string::npos) << r.err;
  };
  const std::string out = dir.string();
  refused({"--simulated", "--spin-deg-s", "1", "--repeats", "0", "--out", out}, "--repeats");
  refused({"--simulated", "--spin-deg-s", "1,-2", "--out", out}, "--spin-deg-s");
  refused({"--simulated", "--spin-deg-s", "1", "--f", "20", "--out", out}, "--f");
  refused({"--simulated", "--spin-deg-s", "1", "--cycles", "0", "--out", out}, "--cycles");
  refused({"--simulated", "--spin-deg-s", "1", "--closed-loop", "sometimes", "--out", out},
          "--closed-loop");
  refused({"--simulated", "--spin-deg-s", "5000", "--out", out}, "--spin-deg-s");
  refused({"--simulated", "--spin-deg-s", "1"}, "--out");
  refused({"--spin-deg-s", "1", "--out", out}, "--simulated");
  refused({"--servo-port", "/dev/null", "--spin-deg-s", "1", "--out", out}, "--imu-port");
  refused({"--servo-port", "/dev/null", "--imu-port", "/dev/null", "--bench-preset", "paper",
           "--spin-deg-s", "1", "--out", out},
          "--bench-preset");
  refused({"--simulated", "--bench-preset", "nope", "--spin-deg-s", "1", "--out", out},
          "--bench-preset");
  EXPECT_FALSE(fs::exists(dir / "sweep.csv"));
  fs::remove_all(dir);
}

// The help shows the defaults a sweep runs with: without --closed-loop it runs open loop (the bare
// flag means "on", which the help must not show as the default), and it says which of the
// defaults are the paper's.
TEST(SweepCommand, HelpShowsTheDefaultsASweepRunsWith) {
  const CliResult help = runCliCapture({"sweep", "--help"});
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("--closed-loop TEXT:{off,on,both}=off"), std::string::npos) << help.out;
  EXPECT_EQ(help.out.find("{off,on,both}=on"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("--repeats INT=3"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("the paper ran each target 5 times"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("the 12 and the spacing are ours"), std::string::npos) << help.out;
}

// The bench flags reach every run: on the "paper" bench (a calibrated model, not data) the spin
// falls well short of the plan, as it does not on the ideal bench (measured 0.44 of it at 1 deg/s).
TEST(SweepCommand, TheBenchModelIsForwardedToTheRuns) {
  const fs::path dir = freshDir("paper");
  const ChildResult r =
      runProgram({"sweep", "--simulated", "--bench-preset", "paper", "--spin-deg-s", "1",
                  "--repeats", "1", "--cycles", "2", "--out", dir.string()});
  ASSERT_TRUE(r.succeeded()) << r.err;
  EXPECT_NE(r.out.find("calibrated model, not data"), std::string::npos) << r.out;
  const device::SweepCsv csv = device::readSweepCsv(dir / "sweep.csv");
  ASSERT_TRUE(csv.ok) << csv.error;
  ASSERT_EQ(csv.rows.size(), 1U);
  EXPECT_LT(csv.rows[0].spinDegPerS / csv.rows[0].spinPlannedDegPerS, 0.9);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ballcloth::cli
