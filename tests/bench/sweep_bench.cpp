// The paper's spin-rate sweep (Fig. 12) as ballcloth-cli runs it: the 12 targets from 0.06 to
// 15 deg/s (device::paperSweepTargets, the CLI's default), 5 repeats, 4 cycles each, on the ideal
// simulated bench at time scale 0, one child process per core: 60 runs. The figure to keep: at
// most 10 s wall on a 2-core machine. Beside it, what one run costs on its own (the process start,
// the map fit, the simulation and the recording) and the program's start alone, to show where
// the time goes.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/cli/child_process_pool.h"
#include "device/run/sweep_plan.h"
#include "model/number_text.h"

namespace ballcloth::cli {
namespace {

namespace fs = std::filesystem;

std::string paperTargets() {
  std::string list;
  for (double w : device::paperSweepTargets()) {
    if (!list.empty()) list += ',';
    list += model::roundTripText(w);
  }
  return list;
}

fs::path benchDir(const std::string& name) {
  return fs::temp_directory_path() / (name + "-" + std::to_string(::getpid()));
}

// Runs the program once; a failure ends the benchmark with the program's stderr.
ChildResult runOrFail(benchmark::State& state, const std::vector<std::string>& args) {
  ChildResult result;
  runChildProcesses({{args}}, 1, [&](std::size_t, const ChildResult& r) {
    result = r;
    return true;
  });
  if (!result.succeeded()) {
    std::string message = "ballcloth-cli failed: ";
    message += result.err;
    state.SkipWithError(message.c_str());
  }
  return result;
}

void BM_PaperSweep(benchmark::State& state) {
  const fs::path dir = benchDir("ballcloth-sweep-bench");
  for (auto _ : state) {
    fs::remove_all(dir);
    const ChildResult r =
        runOrFail(state, {BALLCLOTH_CLI_PATH, "sweep", "--simulated", "--spin-deg-s",
                          paperTargets(), "--repeats", "5", "--cycles", "4", "--out",
                          dir.string(), "--json"});
    if (!r.succeeded()) break;
    const auto j = nlohmann::json::parse(r.out);
    state.counters["runs"] = static_cast<double>(j["rows"].size());
    state.counters["sweep_s"] = j["seconds"].get<double>();
  }
  fs::remove_all(dir);
}
BENCHMARK(BM_PaperSweep)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// The slowest run of that sweep on its own, the way the sweep starts it: 0.5 Hz, 4 cycles plus a
// quarter = 8.5 s of simulated time.
void BM_SweepRunProcess(benchmark::State& state) {
  const fs::path dir = benchDir("ballcloth-sweep-run-bench");
  for (auto _ : state) {
    runOrFail(state, {BALLCLOTH_CLI_PATH, "run", "--simulated", "--spin-deg-s", "1", "--f", "0.5",
                      "--seconds", "8.5", "--time-scale", "0", "--record-dir", dir.string(),
                      "--json"});
  }
  fs::remove_all(dir);
}
BENCHMARK(BM_SweepRunProcess)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

// The cost of starting the program at all: `--version` does nothing else.
void BM_CliProcessStart(benchmark::State& state) {
  for (auto _ : state) runOrFail(state, {BALLCLOTH_CLI_PATH, "--version"});
}
BENCHMARK(BM_CliProcessStart)->Unit(benchmark::kMillisecond)->Iterations(10)->UseRealTime();

}  // namespace
}  // namespace ballcloth::cli
