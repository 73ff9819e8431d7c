#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli/command.h"
#include "device/hand/bench_profile.h"
#include "model/number_text.h"
#include "tests/app/cli/run_cli_support.h"
#include "tests/support/bench_thread.h"

namespace ballcloth::cli {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("ballcloth-cli-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

TEST(RunCommand, SimulatedSpinPrintsTheSummaryAndReplayReproducesIt) {
  const fs::path dir = freshDir("spin");
  const CliResult run =
      runCliCapture({"run", "--simulated", "--spin-deg-s", "20", "--f", "1", "--seconds", "3",
                     "--time-scale", "0", "--record-dir", dir.string(), "--json"});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto live = nlohmann::json::parse(run.out);
  EXPECT_EQ(live["samples"], 151);  // 50 Hz, t = 0 .. 3 s
  EXPECT_DOUBLE_EQ(live["duration_s"].get<double>(), 3.0);
  EXPECT_NEAR(live["mean_spin_deg_s"].get<double>(), 20.0, 3.0);
  EXPECT_NEAR(live["net_rotation_deg"].get<double>(), 60.0, 9.0);
  EXPECT_LT(live["tracking_error_mm"].get<double>(), 1.5);
  EXPECT_EQ(live["dropped_frames"], 0);
  const fs::path session = live["session"].get<std::string>();
  ASSERT_TRUE(fs::exists(session / "session.json"));
  ASSERT_TRUE(fs::exists(session / "samples.csv"));
  EXPECT_EQ(session.parent_path(), dir);

  const CliResult replay = runCliCapture({"replay", session.string(), "--json"});
  ASSERT_EQ(replay.status, 0) << replay.err;
  EXPECT_EQ(nlohmann::json::parse(replay.out), live);

  const CliResult text = runCliCapture({"replay", session.string()});
  ASSERT_EQ(text.status, 0);
  EXPECT_NE(text.out.find("tracking error:"), std::string::npos) << text.out;
  fs::remove_all(dir);
}

// The session.json of a run's --json summary.
nlohmann::json manifestOf(const CliResult& run) {
  const auto summary = nlohmann::json::parse(run.out);
  std::ifstream in(summary.at("session").get<std::string>() + "/session.json");
  return nlohmann::json::parse(in);
}

// The first row of a recorded run's samples.csv: the command at t = 0 comes from the plan alone.
// The z1 and z2 commands samples.csv recorded at run time tS (NaN when no row is at tS). The first
// row a run records may be its first or its second control step, as the hand's thread and the
// run's start meet (and the plan's time then differs in its last bits), so runs are compared at a
// time both recorded, to within rounding.
Eigen::Vector2d commandsAt(const CliResult& run, double tS) {
  std::ifstream in(nlohmann::json::parse(run.out).at("session").get<std::string>() +
                   "/samples.csv");
  std::string header, row;
  std::getline(in, header);
  while (std::getline(in, row)) {
    std::stringstream fields(row);
    std::string t, z1, z2;
    std::getline(fields, t, ',');
    std::getline(fields, z1, ',');
    std::getline(fields, z2, ',');
    if (std::abs(std::stod(t) - tS) < 1e-6) return {std::stod(z1), std::stod(z2)};
  }
  return Eigen::Vector2d::Constant(std::nan(""));
}

// --linear-map plans with a map the caller already has (the sweep hands its fit to its runs): with
// the fit of the same geometry the run records the same k and B and the same plan, and commands
// the same heights at the same time; a map that cannot be inverted is refused by name.
TEST(RunCommand, AGivenLinearMapPlansAsTheFitDoes) {
  const fs::path dir = freshDir("map");
  const CliResult fit = runCliCapture({"fit", "--json"});
  ASSERT_EQ(fit.status, 0) << fit.err;
  const auto f = nlohmann::json::parse(fit.out);
  const auto text = [](double v) { return model::roundTripText(v); };
  const std::string map = text(f["k"].get<double>()) + "," + text(f["B"][0][0].get<double>()) +
                          "," + text(f["B"][0][1].get<double>()) + "," +
                          text(f["B"][1][0].get<double>()) + "," + text(f["B"][1][1].get<double>());
  const std::vector<std::string> run = {"run",          "--simulated", "--spin-deg-s", "10",
                                        "--seconds",    "1",           "--time-scale", "0",
                                        "--record-dir", dir.string(),  "--json"};
  const CliResult fitted = runCliCapture(run);
  std::vector<std::string> withMap = run;
  withMap.insert(withMap.end(), {"--linear-map", map});
  const CliResult given = runCliCapture(withMap);
  ASSERT_EQ(fitted.status, 0) << fitted.err;
  ASSERT_EQ(given.status, 0) << given.err;
  const auto a = manifestOf(fitted);
  const auto b = manifestOf(given);
  EXPECT_EQ(a.at("parameters"), b.at("parameters"));
  EXPECT_EQ(b.at("parameters").at("k"), f["k"]);
  EXPECT_EQ(a.at("plan"), b.at("plan"));
  const Eigen::Vector2d a02 = commandsAt(fitted, 0.2);
  const Eigen::Vector2d b02 = commandsAt(given, 0.2);
  ASSERT_TRUE(a02.allFinite() && b02.allFinite());
  EXPECT_LT((a02 - b02).cwiseAbs().maxCoeff(), 1e-9) << a02.transpose() << " / " << b02.transpose();
  for (const std::string bad : {"0,1,0,0,1", "0.7,1,1,1,1", "nan,1,0,0,1"}) {
    std::vector<std::string> refused = run;
    refused.insert(refused.end(), {"--linear-map", bad});
    const CliResult r = runCliCapture(refused);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.err.find("--linear-map"), std::string::npos) << bad << ": " << r.err;
  }
  fs::remove_all(dir);
}

// --exact plans through the exact inverse: the recording says so, and the run tracks its circle.
TEST(RunCommand, ExactSpinIsRecordedAsExact) {
  const fs::path dir = freshDir("exact");
  const CliResult run =
      runCliCapture({"run", "--simulated", "--spin-deg-s", "16", "--f", "1", "--seconds", "2",
                     "--time-scale", "0", "--record-dir", dir.string(), "--json", "--exact"});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto live = nlohmann::json::parse(run.out);
  EXPECT_EQ(live["samples"], 101);
  EXPECT_LT(live["tracking_error_mm"].get<double>(), 1.5);
  std::ifstream in(fs::path(live["session"].get<std::string>()) / "session.json");
  const auto session = nlohmann::json::parse(in);
  EXPECT_EQ(session["plan"]["inverse"], "exact") << session.dump();
  // The simulated hand's options, as the GUI records them (device/run/hand_record.h).
  EXPECT_EQ(session["ports"]["kind"], "simulated") << session.dump();
  EXPECT_EQ(session["ports"]["time_scale"], 0.0) << session.dump();
  fs::remove_all(dir);
}

TEST(RunCommand, ADamagedCalibrationFileIsRefusedBeforeAnyPortIsOpened) {
  const fs::path dir = freshDir("calibration");
  fs::create_directories(dir);
  const fs::path file = dir / "calibration.json";
  std::ofstream(file) << R"({"format": "ballcloth-fingertip-calibration", "version": 1,
    "fingers": [{"servo_id": 1, "zero_ticks": 2048, "sign": 3, "mm_per_tick": 0.0153},
                {"servo_id": 2, "zero_ticks": 2048, "sign": 1, "mm_per_tick": 0.0153}]})";
  const CliResult run =
      runCliCapture({"run", "--servo-port", (dir / "no-servo").string(), "--imu-port",
                     (dir / "no-imu").string(), "--calibration", file.string(), "--spin-deg-s",
                     "10", "--seconds", "1", "--record-dir", dir.string()});
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find(file.string()), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("sign"), std::string::npos) << run.err;
  EXPECT_EQ(run.err.find("no-servo"), std::string::npos) << "no port may be tried: " << run.err;

  const CliResult simulated = runCliCapture({"run", "--simulated", "--calibration", file.string(),
                                             "--spin-deg-s", "10", "--seconds", "1"});
  EXPECT_EQ(simulated.status, 2);
  EXPECT_NE(simulated.err.find("serial hand"), std::string::npos) << simulated.err;
  fs::remove_all(dir);
}

TEST(RunCommand, SimulatedOrbitRuns) {
  const fs::path dir = freshDir("orbit");
  // kappa = 1/2 repeats after 2 / f = 4 s.
  const CliResult run =
      runCliCapture({"run", "--simulated", "--orbit", "lissajous", "--param", "0.5", "--seconds",
                     "4", "--time-scale", "0", "--record-dir", dir.string(), "--json"});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto live = nlohmann::json::parse(run.out);
  EXPECT_EQ(live["samples"], 201);
  EXPECT_EQ(live["cycles"], 1);
  EXPECT_LT(live["tracking_error_mm"].get<double>(), 1.5);
  fs::remove_all(dir);
}

// Without a plan the run is the default spin, docs/model.md's worked example: 10 deg/s at 0.5 Hz,
// 80 deg in the four cycles of 8 s, inside the travel and the fingers' speed, so the simulated
// ball (rolling as the model says) reaches the target.
TEST(RunCommand, TheDefaultSpinReachesItsTarget) {
  const fs::path dir = freshDir("default");
  const CliResult run = runCliCapture({"run", "--simulated", "--seconds", "8", "--time-scale", "0",
                                       "--record-dir", dir.string(), "--json"});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.err, "") << "the default plan warns of nothing";
  const auto live = nlohmann::json::parse(run.out);
  EXPECT_EQ(live["cycles"], 4);
  EXPECT_NEAR(live["mean_spin_deg_s"].get<double>(), 10.0, 0.5);
  EXPECT_NEAR(live["net_rotation_deg"].get<double>(), 80.0, 4.0);
  std::ifstream in(fs::path(live["session"].get<std::string>()) / "session.json");
  const auto session = nlohmann::json::parse(in);
  EXPECT_EQ(session["plan"]["spin_deg_s"], 10.0);
  EXPECT_EQ(session["plan"]["f_hz"], 0.5);
  fs::remove_all(dir);
}

TEST(RunCommand, BadChoicesAreUsageErrors) {
  // The hand must be chosen exactly once, the plan at most once.
  EXPECT_EQ(runCliCapture({"run", "--spin-deg-s", "10", "--seconds", "1"}).status, 2);
  const CliResult both = runCliCapture(
      {"run", "--simulated", "--spin-deg-s", "10", "--orbit", "line", "--seconds", "1", "--json"});
  EXPECT_EQ(both.status, 2);
  EXPECT_EQ(nlohmann::json::parse(both.out)["ok"], false);
  EXPECT_EQ(runCliCapture({"run", "--simulated", "--spin-deg-s", "10"}).status, 2)
      << "--seconds is required";
  EXPECT_EQ(runCliCapture({"run", "--simulated", "--orbit", "square", "--seconds", "1"}).status, 2);
  const CliResult serial =
      runCliCapture({"run", "--servo-port", "/dev/ttyUSB0", "--spin-deg-s", "5", "--seconds", "1"});
  EXPECT_EQ(serial.status, 2);
  EXPECT_NE(serial.err.find("--imu-port"), std::string::npos) << serial.err;
}

TEST(RunCommand, AnOrbitBeyondTheTravelFailsWithTheAmplitudeThatFits) {
  const CliResult r =
      runCliCapture({"run", "--simulated", "--orbit", "lissajous", "--param", "2", "--seconds", "1",
                     "--time-scale", "0", "--record-dir", freshDir("orbit-travel").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("reduce the amplitude"), std::string::npos) << r.err;
}

TEST(RunCommand, ASpinBeyondTheTravelFailsWithTheFrequencyThatFits) {
  const fs::path dir = freshDir("travel");
  const CliResult r =
      runCliCapture({"run", "--simulated", "--spin-deg-s", "60", "--f", "0.5", "--seconds", "1",
                     "--time-scale", "0", "--record-dir", dir.string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("f >= "), std::string::npos) << r.err;
  // With --json the failure is data too, for the sweep and the GUI that word it themselves.
  const CliResult j =
      runCliCapture({"run", "--simulated", "--spin-deg-s", "60", "--f", "0.5", "--seconds", "1",
                     "--time-scale", "0", "--record-dir", dir.string(), "--json"});
  EXPECT_EQ(j.status, 1);
  const auto out = nlohmann::json::parse(j.out, nullptr, false);
  ASSERT_TRUE(out.is_object()) << j.out;
  EXPECT_EQ(out["ok"], false);
  EXPECT_EQ(out["failure"]["code"], "no_plan") << j.out;
  EXPECT_EQ(out["failure"]["travel"]["code"], "exceeds_travel") << j.out;
  EXPECT_GT(out["failure"]["travel"]["f_min_hz"].get<double>(), 0.5) << j.out;
  EXPECT_EQ(out["failure"]["travel"]["omega_deg_s"], 60.0) << j.out;
  fs::remove_all(dir);
}

TEST(ReplayCommand, RefusesADamagedSessionWithTheLine) {
  const fs::path dir = freshDir("damaged");
  const CliResult run =
      runCliCapture({"run", "--simulated", "--spin-deg-s", "10", "--f", "1", "--seconds", "1",
                     "--time-scale", "0", "--record-dir", dir.string(), "--json"});
  ASSERT_EQ(run.status, 0) << run.err;
  const fs::path session = nlohmann::json::parse(run.out)["session"].get<std::string>();
  {
    std::ofstream out(session / "samples.csv", std::ios::app);
    out << "2.0,broken\n";
  }
  const CliResult replay = runCliCapture({"replay", session.string()});
  EXPECT_EQ(replay.status, 1);
  EXPECT_NE(replay.err.find("line 53"), std::string::npos) << replay.err;  // header + 51 rows + 1
  EXPECT_EQ(runCliCapture({"replay", (dir / "nothing-here").string()}).status, 1);
  fs::remove_all(dir);
}

// A bench profile gives the serial hand its ports, calibration and IMU correction: the run on
// ballcloth-sim records the correction in session.json and the raw readings beside the corrected.
TEST(RunCommand, AProfileGivesThePortsAndTheImuCorrection) {
  testing::BenchThread bench("run-profile");
  ASSERT_TRUE(bench.ok()) << bench.error();
  device::BenchProfile profile;
  profile.servo = device::ProfilePort{bench.servoLink(), "", 57600};
  device::ProfileImu imu;
  imu.port = device::ProfilePort{bench.imuLink(), "", 115200};
  imu.correction.gyroBiasDps = {0.5, -0.3, 0.2};
  profile.imu = imu;
  profile.calibration = device::dxl::FingertipCalibration{};
  const fs::path dir = freshDir("profile");
  fs::create_directories(dir);
  const std::string file = (dir / "bench.json").string();
  ASSERT_EQ(device::saveBenchProfile(file, profile), "");
  const CliResult run = runCliCapture({"run", "--profile", file, "--spin-deg-s", "10", "--seconds",
                                       "1", "--record-dir", (dir / "rec").string(), "--json"});
  ASSERT_EQ(run.status, 0) << run.err << run.out;
  const fs::path session = nlohmann::json::parse(run.out)["session"].get<std::string>();
  const auto manifest = nlohmann::json::parse(std::ifstream(session / "session.json"));
  EXPECT_EQ(manifest["imu_correction"]["gyro_bias_dps"], nlohmann::json({0.5, -0.3, 0.2}));
  EXPECT_EQ(manifest["ports"]["imu_port"], bench.imuLink());
  std::ifstream csv(session / "samples.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_NE(header.find(",gyro_raw_x_dps,gyro_raw_y_dps,gyro_raw_z_dps,acc_raw_x_g"),
            std::string::npos)
      << header;

  const CliResult bad = runCliCapture(
      {"run", "--profile", (dir / "none.json").string(), "--spin-deg-s", "10", "--seconds", "1"});
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("missing or not readable"), std::string::npos) << bad.err;
  fs::remove_all(dir);
}

// --closed-loop on a bench that spins the ball at 0.7 of the model: the summary reaches the target
// and says where the loop ended, and the replay of the session shows the same.
TEST(RunCommand, ClosedLoopSpinReachesTheTargetAndTheReplayShowsTheController) {
  const fs::path dir = freshDir("closed-loop");
  const CliResult run =
      runCliCapture({"run", "--simulated", "--spin-deg-s", "10", "--f", "0.5", "--seconds", "30",
                     "--time-scale", "0", "--rolling-efficiency", "0.7", "--closed-loop",
                     "--record-dir", dir.string(), "--json"});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto live = nlohmann::json::parse(run.out);
  EXPECT_EQ(live["cycles"], 15);
  EXPECT_NEAR(live["spin_rate_final_deg_s"].get<double>(), 10.0, 1.0);
  ASSERT_TRUE(live.contains("controller")) << run.out;
  EXPECT_EQ(live["controller"]["kind"], "spin_rate");
  EXPECT_NEAR(live["controller"]["efficiency"].get<double>(), 0.7, 0.1);
  EXPECT_EQ(live["controller"]["saturated"], false);
  EXPECT_GT(live["controller"]["c_mm"].get<double>(), 10.0);
  const CliResult replay = runCliCapture({"replay", live["session"].get<std::string>(), "--json"});
  ASSERT_EQ(replay.status, 0) << replay.err;
  EXPECT_EQ(nlohmann::json::parse(replay.out), live);
  const CliResult text = runCliCapture({"replay", live["session"].get<std::string>()});
  EXPECT_NE(text.out.find("closed loop:"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("on target"), std::string::npos) << text.out;
  fs::remove_all(dir);
}

// --track-by and --learn-from choose the estimates, session.json records them with the learning's
// lead, and a bad name or the learning's options without --learn are refused.
TEST(RunCommand, TheEstimatesAreChosenRecordedAndChecked) {
  const fs::path dir = freshDir("estimates");
  const CliResult run = runCliCapture(
      {"run",  "--simulated",  "--orbit", "ellipse", "--param",      "1",         "--seconds",
       "6",    "--time-scale", "0",       "--learn", "--learn-from", "kinematic", "--learn-lag-s",
       "0.03", "--track-by",   "gyro",    "--json",  "--record-dir", dir.string()});
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["tracking_estimate"], "gyro");
  EXPECT_EQ(j["controller"]["learn_from"], "kinematic");
  EXPECT_DOUBLE_EQ(j["controller"]["lead_s"].get<double>(), 0.03);
  EXPECT_LT(j["controller"]["convergence"].get<double>(), 1.0);
  ASSERT_TRUE(j["slip_indicator"].is_number());
  EXPECT_NEAR(j["slip_indicator"].get<double>(), 1.0, 0.02);  // the ideal bench does not slip
  const fs::path session = fs::directory_iterator(dir)->path();
  std::ifstream in(session / "session.json");
  const nlohmann::json manifest = nlohmann::json::parse(in);
  EXPECT_EQ(manifest["plan"]["tracking_estimate"], "gyro");
  EXPECT_EQ(manifest["plan"]["learn_from"], "kinematic");
  fs::remove_all(dir);

  const CliResult badName = runCliCapture({"run", "--simulated", "--orbit", "circle", "--seconds",
                                           "1", "--track-by", "imu", "--time-scale", "0"});
  EXPECT_NE(badName.status, 0);
  EXPECT_NE(badName.err.find("--track-by"), std::string::npos) << badName.err;
  const CliResult withoutLearn = runCliCapture(
      {"run", "--simulated", "--orbit", "circle", "--seconds", "1", "--learn-from", "gyro"});
  EXPECT_NE(withoutLearn.status, 0);
  EXPECT_NE(withoutLearn.err.find("go with --learn"), std::string::npos) << withoutLearn.err;
}

// --learn: the summary names the learning controller and what it learned from; the session keeps
// the commanded path (samples.csv's Xcc_mm, Ycc_mm), before the estimates, and replays to the same
// summary.
TEST(RunCommand, LearnedOrbitPrintsTheLearningControllerAndReplaysWithItsCommand) {
  const fs::path dir = freshDir("learn");
  const CliResult run = runCliCapture({"run", "--simulated", "--orbit", "ellipse", "--param", "1",
                                       "--seconds", "12", "--time-scale", "0", "--learn",
                                       "--learn-gain", "0.5", "--record-dir", dir.string()});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("orbit learning:    gain 0.5"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("final tracking:"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("learning from the fused estimate"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("mean |Xcr - Xcf (fused)|"), std::string::npos) << run.out;
  ASSERT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  const fs::path session = fs::directory_iterator(dir)->path();
  std::ifstream csv(session / "samples.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_TRUE(header.ends_with(",Xcc_mm,Ycc_mm,Xck_mm,Yck_mm,Xcf_mm,Ycf_mm")) << header;
  const CliResult text = runCliCapture({"replay", session.string()});
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("orbit learning:    gain 0.5"), std::string::npos) << text.out;
  const CliResult json = runCliCapture({"replay", session.string(), "--json"});
  ASSERT_EQ(json.status, 0) << json.err;
  EXPECT_EQ(nlohmann::json::parse(json.out)["controller"]["kind"], "orbit_learning");
  fs::remove_all(dir);
}

// A session recorded before the manifest and the command columns (schema 1) still replays.
TEST(ReplayCommand, ReadsASessionOfTheFirstSchema) {
  const fs::path session =
      fs::path(BALLCLOTH_SOURCE_DIR) / "tests/device/recording/data/schema1-cli-simulated";
  const CliResult replay = runCliCapture({"replay", session.string(), "--json"});
  ASSERT_EQ(replay.status, 0) << replay.err;
  EXPECT_GT(nlohmann::json::parse(replay.out)["samples"].get<long>(), 0);
}

// Every feedback option refuses a bad value or a plan it does not suit, naming itself.
TEST(RunCommand, FeedbackOptionsRefuseBadValuesByName) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--closed-loop", "--f-max-hz", "0"}, "--f-max-hz"},
      {{"--closed-loop", "--f-max-hz", "0.3"}, "--f-max-hz"},
      {{"--f-max-hz", "1.0"}, "--f-max-hz"},
      {{"--closed-loop", "--orbit", "line"}, "--closed-loop"},
      {{"--closed-loop", "--exact"}, "--closed-loop"},
      {{"--learn"}, "--learn"},
      {{"--learn", "--orbit", "line", "--learn-gain", "1.5"}, "--learn-gain"},
      {{"--learn", "--orbit", "line", "--learn-gain", "nan"}, "--learn-gain"},
      {{"--orbit", "line", "--learn-gain", "0.2"}, "--learn-gain"},
      {{"--learn", "--orbit", "line", "--learn-limit-mm", "-1"}, "--learn-limit-mm"}};
  for (const auto& [extra, name] : cases) {
    std::vector<std::string> args = {"run", "--simulated", "--seconds", "1", "--time-scale", "0"};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliResult r = runCliCapture(args);
    EXPECT_NE(r.status, 0) << name;
    EXPECT_NE((r.out + r.err).find(name), std::string::npos) << name << ": " << r.out << r.err;
  }
}

}  // namespace
}  // namespace ballcloth::cli

namespace ballcloth::cli {
namespace {

// The worked example's first cycle on the physics bench: it runs end to end, the session records
// the physics plant and its settings, and the truth is the physics ball's (it turns at all, and
// its contact stays near the planned circle).
TEST(RunCommand, ThePhysicsBenchRunsEndToEndAndIsRecorded) {
  const fs::path dir = freshDir("physics");
  const CliResult run = runCliCapture(
      {"run", "--simulated", "--bench-preset", "physics", "--physics-lattice-divisions", "5",
       "--seconds", "2", "--time-scale", "0", "--record-dir", dir.string(), "--json"});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto live = nlohmann::json::parse(run.out);
  EXPECT_EQ(live["samples"], 101);
  ASSERT_TRUE(live.contains("truth"));
  EXPECT_GT(live["truth"]["net_rotation_deg"].get<double>(), 5.0);
  EXPECT_LT(live["truth"]["tracking_error_mm"].get<double>(), 3.0);
  std::ifstream in(fs::path(live["session"].get<std::string>()) / "session.json");
  const auto session = nlohmann::json::parse(in);
  const auto& bench = session.at("ports").at("bench_model");
  EXPECT_EQ(bench.at("plant"), "physics");
  EXPECT_EQ(bench.at("preset"), "physics+overrides");
  EXPECT_EQ(bench.at("physics").at("lattice_divisions"), 5);
  fs::remove_all(dir);

  const CliResult text = runCliCapture({"run", "--simulated", "--bench-preset", "physics",
                                        "--physics-lattice-divisions", "5", "--seconds", "1",
                                        "--time-scale", "0", "--record-dir", dir.string()});
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("physics bench"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("a model, not data"), std::string::npos) << text.out;
  fs::remove_all(dir);
}

TEST(RunCommand, ThePhysicsBenchRefusesASpinEfficiency) {
  const CliResult r = runCliCapture({"run", "--simulated", "--bench-preset", "physics",
                                     "--spin-efficiency", "0.55", "--seconds", "1"});
  EXPECT_EQ(r.status, kExitUsage);
  EXPECT_NE(r.err.find("physics bench takes no spin efficiency"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace ballcloth::cli
