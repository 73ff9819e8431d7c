// ballcloth-cli sweep: the spin-rate sweep (device/run/sweep_plan.h, the paper's Fig. 12). Each run
// is a normal recorded session made by this program's own `run` subcommand in a child process;
// the sweep scores the recorded sessions (sweep_measurement.h), merges the rows into DIR/sweep.csv
// (sweep_table.h) and draws the figures (sweep_plot.h). SIGINT or SIGTERM (Ctrl-C, the GUI's
// Cancel) stops the runs still going and keeps the finished ones: their rows go into the table and
// the figures, and the exit status is kExitStopped.
#include <algorithm>
#include <stdexcept>
#include <chrono>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "app/cli/child_process_pool.h"
#include "app/cli/command.h"
#include "app/cli/json_output.h"
#include "app/cli/stop_signals.h"
#include "app/common/bench_model_options.h"
#include "device/recording/session_reader.h"
#include "device/run/run_controller.h"
#include "device/run/sweep_measurement.h"
#include "device/run/sweep_plot.h"
#include "model/linear_map.h"
#include "model/number_text.h"

namespace ballcloth::cli {
namespace {

namespace fs = std::filesystem;

// The simulated hand's options that `run` takes, forwarded to every child: the bench model
// (app/common/bench_model_options.h), the time scale and the noise seed.
struct SimulatedBenchOptions {
  double timeScale = 0.0;
  app::BenchModelCliOptions model;
  std::uint64_t seed = 1;
};

struct SweepCommandOptions {
  std::vector<double> targetsDegPerS;
  int repeats = 3;
  std::string closedLoop = "off";
  double fHz = device::kDefaultSpinFHz;
  int cycles = 4;
  bool simulated = false;
  std::string servoPort;
  std::string imuPort;
  SimulatedBenchOptions bench;
  std::string outDir;
  bool json = false;
  int parallel = 0;  // 0: one per core
  model::Params params;
};

std::string loopName(bool closed) { return closed ? "closed" : "open"; }

std::string jobLabel(const device::SweepJob& job) {
  return "target " + model::numberText(job.target.targetDegPerS) + " deg/s, repeat " +
         std::to_string(job.repeat) + " (" + loopName(job.closedLoop) + " loop)";
}

fs::path jobRecordDir(const fs::path& out, const device::SweepJob& job) {
  return out / "runs" /
         ("w" + model::roundTripText(job.target.targetDegPerS) + "-" + loopName(job.closedLoop) +
          "-" + std::to_string(job.repeat));
}

// Says on every figure where the runs came from; a simulated bench is a model, not data.
std::string caption(const SweepCommandOptions& o, const device::BenchModel& bench) {
  if (!o.simulated) return "bench hand on " + o.servoPort + " and " + o.imuPort;
  if (bench == device::BenchModel{}) {
    return "simulated bench, ideal (the planner's own model, not data)";
  }
  if (bench.preset == "paper") {
    return "simulated bench, preset paper: a calibrated model, not data";
  }
  return "simulated bench, preset " + bench.preset + ": a model, not data";
}

std::vector<std::string> childArguments(const SweepCommandOptions& o,
                                        const device::BenchModel& bench,
                                        const device::SweepJob& job, std::size_t index,
                                        const fs::path& recordDir) {
  using model::roundTripText;
  std::vector<std::string> a = {"/proc/self/exe",
                                "run",
                                "--spin-deg-s",
                                roundTripText(job.target.targetDegPerS),
                                "--f",
                                roundTripText(job.target.fHz),
                                "--seconds",
                                roundTripText(job.target.seconds),
                                "--record-dir",
                                recordDir.string(),
                                "--json",
                                "--a",
                                roundTripText(o.params.a),
                                "--A",
                                roundTripText(o.params.A),
                                "--R",
                                roundTripText(o.params.R)};
  if (job.closedLoop) a.emplace_back("--closed-loop");
  if (o.simulated) {
    // Each run draws its own noise, so repeats differ as runs on a bench do.
    const std::uint64_t seed = o.bench.seed + index;
    for (const std::string& s : {std::string("--simulated"), std::string("--time-scale"),
                                 roundTripText(o.bench.timeScale), std::string("--seed"),
                                 std::to_string(seed)}) {
      a.push_back(s);
    }
    for (std::string& s : app::benchModelArguments(bench)) a.push_back(std::move(s));
  } else {
    for (const std::string& s : {std::string("--servo-port"), o.servoPort,
                                 std::string("--imu-port"), o.imuPort}) {
      a.push_back(s);
    }
  }
  return a;
}

// The last non-empty line of a child's stderr: `run` reports its failure there.
std::string lastLine(const std::string& text) {
  std::string t = text;
  while (!t.empty() && (t.back() == '\n' || t.back() == '\r')) t.pop_back();
  const std::size_t nl = t.rfind('\n');
  return nl == std::string::npos ? t : t.substr(nl + 1);
}

nlohmann::json toJson(const device::SweepRow& r) {
  return {{"target_deg_s", r.targetDegPerS},       {"repeat", r.repeat},
          {"closed_loop", r.closedLoop},           {"f_hz", r.fHz},
          {"radius_mm", r.radiusMm},               {"radius_planned_mm", r.radiusPlannedMm},
          {"spin_deg_s", r.spinDegPerS},           {"spin_planned_deg_s", r.spinPlannedDegPerS},
          {"session", r.session}};
}

int runSweep(const SweepCommandOptions& o, Io& io) {
  const auto started = std::chrono::steady_clock::now();
  const auto fail = [&](const std::string& message, int status) {
    return reportFailure(io, "sweep", message, status, o.json);
  };
  const bool serial = !o.servoPort.empty() || !o.imuPort.empty();
  if (o.simulated == serial) {
    return fail("choose the hand: --simulated, or --servo-port P and --imu-port P", kExitUsage);
  }
  if (serial && (o.servoPort.empty() || o.imuPort.empty())) {
    return fail("--servo-port and --imu-port: the bench hand needs both", kExitUsage);
  }
  if (auto error = model::validate(o.params)) return fail(*error, kExitUsage);
  const app::BenchModelResolve resolved = app::resolveBenchModelFor(o.bench.model, !serial);
  if (!resolved.error.empty()) return fail(resolved.error, kExitUsage);
  const device::BenchModel& bench = resolved.model;
  device::SweepRequest request;
  request.targetsDegPerS = o.targetsDegPerS;
  request.repeats = o.repeats;
  request.loops = o.closedLoop == "both" ? device::SweepLoops::kBoth
                  : o.closedLoop == "on" ? device::SweepLoops::kClosed
                                         : device::SweepLoops::kOpen;
  request.fHz = o.fHz;
  request.cycles = o.cycles;
  if (auto error = device::validate(request)) return fail(*error, kExitUsage);

  const model::LinearFit fit = model::fitLinearMap(o.params);
  if (!fit.ok) return fail("fitting the linear map failed: " + fit.error, kExitFailure);
  const double zLimitMm = device::RunOptions{}.zLimitMm;
  const device::SweepSchedule schedule = device::scheduleSweep(request, fit.map, o.params, zLimitMm);
  if (!schedule.ok) return fail("--spin-deg-s: " + schedule.error, kExitUsage);

  const fs::path out = fs::absolute(o.outDir);
  const fs::path csvFile = out / "sweep.csv";
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) return fail("--out: cannot create " + out.string() + ": " + ec.message(), kExitFailure);
  device::SweepCsv existing = device::readSweepCsv(csvFile);
  if (!existing.ok) return fail(existing.error, kExitFailure);

  std::vector<ChildJob> children;
  for (std::size_t i = 0; i < schedule.jobs.size(); ++i) {
    const fs::path recordDir = jobRecordDir(out, schedule.jobs[i]);
    children.push_back({childArguments(o, bench, schedule.jobs[i], i, recordDir)});
  }
  const int cores = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  const int parallel = !o.simulated ? 1 : o.parallel > 0 ? o.parallel : cores;

  std::vector<device::SweepRow> rows;
  std::string failure;
  std::size_t finished = 0;
  const StopSignals stopSignals;
  const auto onRunDone = [&](std::size_t index, const ChildResult& result) {
    const device::SweepJob& job = schedule.jobs[index];
    // Ctrl-C reaches the children too: a run that a stop ended is not a failure.
    if (!result.succeeded() && stopSignals.stopRequested()) return false;
    if (!result.succeeded()) {
      failure = jobLabel(job) + ": " +
                (result.spawned ? "the run exited with status " +
                                      std::to_string(result.exitStatus) + ": " +
                                      lastLine(result.err)
                                : result.err);
      return false;
    }
    std::string session;
    try {
      session = nlohmann::json::parse(result.out).at("session").get<std::string>();
    } catch (const nlohmann::json::exception& e) {
      failure = jobLabel(job) + ": the run's summary is not the JSON expected: " + e.what();
      return false;
    }
    const device::SweepMeasurement m = device::measureSweepRun(device::readSession(session), job);
    if (!m.ok) {
      failure = jobLabel(job) + ": " + m.error;
      return false;
    }
    rows.push_back(m.row);
    ++finished;
    io.err << "run " << finished << " of " << children.size() << ": " << jobLabel(job)
           << ": radius " << model::numberText(m.row.radiusMm) << " mm, spin "
           << model::numberText(m.row.spinDegPerS) << " deg/s\n";
    return true;
  };
  runChildProcesses(children, parallel, onRunDone, [&] { return stopSignals.stopRequested(); });
  const bool stopped = failure.empty() && stopSignals.stopRequested();
  if (stopped) io.err << "stopped: " << finished << " of " << children.size() << " runs finished\n";
  if (!failure.empty()) {
    // The finished runs are kept: their sessions are on disk and their rows go into the table.
    if (!rows.empty()) {
      (void)device::writeSweepCsv(csvFile, device::mergeSweepRows(existing.rows, rows));
    }
    return fail(failure, kExitFailure);
  }

  const std::vector<device::SweepRow> table = device::mergeSweepRows(existing.rows, rows);
  if (std::string error = device::writeSweepCsv(csvFile, table); !error.empty()) {
    return fail(error, kExitFailure);
  }
  std::vector<fs::path> plots;
  if (!table.empty()) {  // a sweep stopped before its first run ended has nothing to draw
    device::SweepPlotInput plot = device::sweepPlotInput(table, o.fHz, fit.map, o.params, zLimitMm);
    plot.caption = caption(o, bench);
    std::string plotError;
    plots = device::drawSweepPlots(plot, out, plotError);
    if (!plotError.empty()) return fail(plotError, kExitFailure);
  }
  const int status = stopped ? kExitStopped : kExitOk;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  if (o.json) {
    nlohmann::json j = {{"rows", nlohmann::json::array()},
                        {"csv", csvFile.string()},
                        {"plots", nlohmann::json::array()},
                        {"seconds", seconds}};
    for (const device::SweepRow& r : table) j["rows"].push_back(toJson(r));
    for (const fs::path& p : plots) j["plots"].push_back(p.string());
    if (stopped) {
      j["stopped"] = true;
      j["runs_planned"] = children.size();
    }
    printJson(io.out, j);
    return status;
  }
  if (stopped) io.out << "stopped: " << rows.size() << " of " << children.size() << " runs\n";
  io.out << "runs:    " << rows.size() << " (" << table.size() << " rows in the table)\n"
         << "table:   " << csvFile.string() << "\n";
  for (const fs::path& p : plots) io.out << "plot:    " << p.string() << "\n";
  io.out << "time:    " << model::numberText(seconds) << " s\n"
         << "source:  " << caption(o, bench) << "\n";
  return status;
}

}  // namespace

void addSweepCommand(CLI::App& app, Action& action) {
  auto opts = std::make_shared<SweepCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "sweep",
      "Spin-rate sweep (the paper's Fig. 12): run each target spin rate several times, record "
      "every run, write DIR/sweep.csv and the radius and spin plots (PNG and SVG). On the "
      "simulated hand the figures come from a model, not from data");
  opts->targetsDegPerS = device::paperSweepTargets();
  std::string paperTargets;
  for (double w : opts->targetsDegPerS) {
    if (!paperTargets.empty()) paperTargets += ',';
    paperTargets += model::numberText(w);
  }
  sub->add_option("--spin-deg-s", opts->targetsDegPerS,
                  "target spin rates, deg/s, comma-separated (e.g. 0.06,1,5,10); the default is "
                  "12 targets evenly spaced on a log scale over the paper's range, 0.06 to 15 "
                  "deg/s (the range is the paper's, the 12 and the spacing are ours; "
                  "docs/model.md section 13)")
      ->default_str(paperTargets)
      ->delimiter(',');
  sub->add_option("--repeats", opts->repeats, "runs per target (the paper ran each target 5 times)")
      ->capture_default_str();
  // The bare flag takes default_str ("on"); the help shows what a sweep without the flag runs.
  sub->add_option("--closed-loop", opts->closedLoop,
                  "feedback: off (without the flag), on (the bare flag) or both (each target open "
                  "and closed loop). A sweep into a DIR that has a sweep.csv merges into it: its "
                  "series (target, loop) replace the old ones, the others stay")
      ->expected(0, 1)
      ->default_str("on")
      ->option_text("TEXT:{off,on,both}=off")
      ->check(CLI::IsMember({"off", "on", "both"}));
  sub->add_option("--f", opts->fHz,
                  "f of the contact point's circle, Hz (the default is ours); a target that needs "
                  "more finger travel than the hand has at this f runs at the lowest f that fits")
      ->capture_default_str();
  sub->add_option("--cycles", opts->cycles, "whole cycles per run (the default is ours)")
      ->capture_default_str();
  sub->add_flag("--simulated", opts->simulated,
                "use the simulated hand (runs in parallel, one process per core)");
  sub->add_option("--servo-port", opts->servoPort, "Dynamixel bus port of the bench hand");
  sub->add_option("--imu-port", opts->imuPort, "IMU port of the bench hand");
  sub->add_option("--out", opts->outDir, "folder for sweep.csv, the plots and the runs' sessions")
      ->required();
  sub->add_flag("--json", opts->json,
                "print {rows, csv, plots, seconds} as JSON (with stopped and runs_planned when "
                "SIGINT or SIGTERM stopped the sweep: the finished runs are kept, exit status 130)");
  sub->add_option("--parallel", opts->parallel,
                  "simulated hand: processes at a time (default: one per core)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--time-scale", opts->bench.timeScale,
                  "simulated hand: X times real time, 0 = as fast as it computes")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app::addBenchModelOptions(*sub, opts->bench.model);
  sub->add_option("--seed", opts->bench.seed,
                  "simulated hand: noise seed of the first run; run k uses seed + k - 1")
      ->capture_default_str();
  addParamsOptions(*sub, opts->params);
  sub->callback([opts, &action] { action = [opts](Io& io) { return runSweep(*opts, io); }; });
}

}  // namespace ballcloth::cli
