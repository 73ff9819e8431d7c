// What recording costs the thread that polls the run (the GUI's UI thread polls every 20 ms and
// gets 4 rows at a 200 Hz IMU): SessionWriter called directly (format, write, and an fsync on the
// poll that finds the last flush 0.5 s old) against SessionRecorder (copy into a queue; a thread
// of its own formats, writes and fsyncs). Polls are paced at 20 ms of wall time like the GUI's, so
// the fsyncs fall on the same share of polls as in a run. Time is per poll; max_ms is the worst
// poll, the stall a person would see. The folder is the temp directory (TMPDIR), on the disk
// whose fsync is measured.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>

#include "device/recording/session_recorder.h"
#include "device/recording/session_writer.h"

namespace ballcloth::device {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int kRowsPerPoll = 4;
constexpr auto kPollPeriod = std::chrono::milliseconds(20);
constexpr int kPolls = 250;  // 5 s of a run: ten flushes

// A row with full-length numbers in every column, as a run writes them.
SessionRow pollRow(long i) {
  const double t = 0.005 * static_cast<double>(i);
  SessionRow r;
  r.sample.tS = t;
  r.sample.zCmdMm = {12.345678 * std::sin(t), -3.21 * std::cos(t)};
  r.sample.zMm = r.sample.zCmdMm * 0.999;
  r.sample.gyroDps = Eigen::Vector3d(1.2345, -23.456, 0.789) * std::cos(t);
  r.sample.accG = {0.01, -0.02, 0.999};
  r.sample.anglesDeg = Eigen::Vector3d(1.5, -2.25, 179.9) * std::sin(t);
  r.XcrMm = {10.0 * std::cos(t), -10.0 * std::sin(t)};
  r.XceMm = r.XcrMm * 1.001;
  return r;
}

fs::path benchDir(const char* name) {
  const fs::path dir = fs::temp_directory_path() /
                       (std::string("ballcloth-bench-") + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

// Runs kPolls paced polls; poll(i) does one poll's recording work. Reports manual time per poll
// and the worst poll.
template <typename Poll>
void pacedPolls(benchmark::State& state, Poll poll) {
  long row = 0;
  double worstS = 0.0;
  auto next = Clock::now();
  for (auto _ : state) {
    const auto t0 = Clock::now();
    poll(row);
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    row += kRowsPerPoll;
    state.SetIterationTime(s);
    worstS = std::max(worstS, s);
    next += kPollPeriod;
    std::this_thread::sleep_until(next);
  }
  state.counters["max_ms"] = worstS * 1e3;
  state.SetItemsProcessed(row);
}

void BM_RecordPollDirectWriter(benchmark::State& state) {
  const fs::path dir = benchDir("direct");
  SessionWriter w;
  if (const std::string e = w.open(dir, SessionInfo{}); !e.empty()) {
    state.SkipWithError(e.c_str());
    return;
  }
  pacedPolls(state, [&](long row) {
    for (int k = 0; k < kRowsPerPoll; ++k) w.append(pollRow(row + k));
    w.flushIfDue();
  });
  w.close();
  fs::remove_all(dir);
}
BENCHMARK(BM_RecordPollDirectWriter)
    ->Iterations(kPolls)
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond);

void BM_RecordPollQueued(benchmark::State& state) {
  const fs::path dir = benchDir("queued");
  SessionRecorder r;
  if (const std::string e = r.open(dir, SessionInfo{}); !e.empty()) {
    state.SkipWithError(e.c_str());
    return;
  }
  pacedPolls(state, [&](long row) {
    for (int k = 0; k < kRowsPerPoll; ++k) r.append(pollRow(row + k));
  });
  const auto t0 = Clock::now();
  r.close();
  state.counters["close_ms"] =
      std::chrono::duration<double>(Clock::now() - t0).count() * 1e3;  // blocks: last fsync, json
  fs::remove_all(dir);
}
BENCHMARK(BM_RecordPollQueued)->Iterations(kPolls)->UseManualTime()->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace ballcloth::device
