// The serial hand's links on pseudo-terminals beside heavy disk writers (tests/support/
// disk_writers.h: threads each writing 200 MB files with fsync, in a loop), the load under which
// pty bytes wait in the kernel's tty work queue (docs/hardware.md, "Link watch"):
//   BM_PtyLinksUnderDiskWriters/N: N writer threads (0: a quiet disk; 2: the busy-disk test's;
//     4: that test beside a second writer of the same kind; 8: beside three) while a serial hand
//     with its torque on runs against ballcloth-sim's bench (on a thread, IMU at 200 Hz) for
//     BALLCLOTH_BENCH_DISK_SECONDS (default 20). Reports the servo loop's SYNC READ round trips
//     (p50, p99, max), the gaps between IMU samples as the consumer takes them (p99, max), the
//     longest hold a probe pty beside them saw (tests/support/pty_stall_probe.h), the disk's write
//     rate, and whether a link fell in doubt or was lost (with the torque-off cause as the label).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "device/hand/serial_hand.h"
#include "tests/bench/percentile.h"
#include "tests/support/bench_thread.h"
#include "tests/support/disk_writers.h"
#include "tests/support/pty_stall_probe.h"

namespace ballcloth::device {
namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

void BM_PtyLinksUnderDiskWriters(benchmark::State& state) {
  const int writers = static_cast<int>(state.range(0));
  const char* env = std::getenv("BALLCLOTH_BENCH_DISK_SECONDS");
  const double seconds = env != nullptr ? std::atof(env) : 20.0;
  BenchOptions bench;
  bench.imuRateHz = 200.0;
  testing::BenchThread sim("disk-load-" + std::to_string(writers), bench);
  if (!sim.ok()) {
    state.SkipWithError(sim.error().c_str());
    return;
  }
  const fs::path dir = sim.dir();
  SerialHandOptions options;
  options.ports = {sim.servoLink(), sim.imuLink(), 57600, 115200};
  SerialHand hand(options);
  if (const std::string e = hand.connect().message; !e.empty()) {
    state.SkipWithError(e.c_str());
    return;
  }
  hand.setTorque(true);
  std::vector<double> gapsMs;
  int servoDoubts = 0;
  bool servoLost = false;
  bool imuLost = false;
  std::string cause;
  long megabytes = 0;
  double probeMaxMs = 0.0;
  double wallS = 0.0;
  for (auto _ : state) {
    testing::PtyStallProbe probe;
    testing::DiskWriters disk(dir, writers, 1000);
    const auto start = Clock::now();
    auto last = start;
    LinkState servoBefore = LinkState::kUp;
    std::vector<Sample> samples;
    while (Clock::now() - start < std::chrono::duration<double>(seconds)) {
      samples.clear();
      if (hand.takeSamples(samples) > 0) {
        const auto now = Clock::now();
        gapsMs.push_back(std::chrono::duration<double, std::milli>(now - last).count());
        last = now;
      }
      const HandStatus s = hand.status();
      if (s.servoLink == LinkState::kConnecting && servoBefore != LinkState::kConnecting) {
        ++servoDoubts;
      }
      servoBefore = s.servoLink;
      servoLost = servoLost || s.servoLink == LinkState::kLost;
      imuLost = imuLost || s.imuLink == LinkState::kLost;
      if (!s.torqueOn && cause.empty()) cause = s.torqueOffCause;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    wallS = std::chrono::duration<double>(Clock::now() - start).count();
    megabytes = disk.megabytesWritten();
    probeMaxMs = probe.longestDelayS() * 1000.0;
  }
  const SerialHand::RoundTrips trips = hand.servoRoundTrips();
  hand.disconnect();
  state.counters["writers"] = writers;
  state.counters["disk_mb_s"] = static_cast<double>(megabytes) / wallS;
  state.counters["servo_rt_p50_ms"] = trips.p50Ms;
  state.counters["servo_rt_p99_ms"] = trips.p99Ms;
  state.counters["servo_rt_max_ms"] = trips.maxMs;
  state.counters["imu_gap_p99_ms"] = bench::percentile(gapsMs, 0.99);
  state.counters["imu_gap_max_ms"] = bench::percentile(gapsMs, 1.0);
  state.counters["probe_max_ms"] = probeMaxMs;
  state.counters["servo_doubts"] = servoDoubts;
  state.counters["servo_lost"] = servoLost ? 1 : 0;
  state.counters["imu_lost"] = imuLost ? 1 : 0;
  state.SetLabel(cause.empty() ? "torque stayed on" : "torque off: " + cause);
}
BENCHMARK(BM_PtyLinksUnderDiskWriters)
    ->Arg(0)
    ->Arg(2)
    ->Arg(4)
    ->Arg(8)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace
}  // namespace ballcloth::device
