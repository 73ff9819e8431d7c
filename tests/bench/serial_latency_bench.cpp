// The serial hand's IMU path end to end, on pseudo-terminals:
//   BM_SerialImuLatency: an IMU frame set written on the pty -> the Sample leaving takeSamples(), at
//     200 Hz; median and 99th percentile in ms. The consumer polls every 0.1 ms, so at most 0.1 ms
//     of the figure is the consumer's own.
//   BM_SerialHandCpu: CPU time (getrusage) of the serial hand and its consumer while it runs against
//     ballcloth-sim's bench (forked, IMU at 200 Hz), as a percentage of one core; the simulator's
//     own share is reported too. Runs BALLCLOTH_BENCH_CPU_SECONDS (default 10; 60 for a steadier
//     figure).
#include <benchmark/benchmark.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>
#include <vector>

#include "device/hand/serial_hand.h"
#include "device/emulators/bench_server.h"
#include "device/emulators/dynamixel_bus_sim.h"
#include "device/emulators/pseudo_terminal.h"
#include "device/witmotion/frame.h"
#include "device/witmotion/frame_encoder.h"
#include "tests/bench/percentile.h"

namespace ballcloth::device {
namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

constexpr double kRateHz = 200.0;

fs::path benchDir(const char* name) {
  const fs::path dir = fs::temp_directory_path() /
                       (std::string("ballcloth_bench_") + name + "_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir;
}

double cpuSeconds(const rusage& r) {
  return r.ru_utime.tv_sec + r.ru_stime.tv_sec + 1e-6 * (r.ru_utime.tv_usec + r.ru_stime.tv_usec);
}

// Serves the servo bus on a pty in a thread, for a hand that needs its servos to answer.
class ServoBusThread {
 public:
  explicit ServoBusThread(std::unique_ptr<PseudoTerminal> pty)
      : pty_(std::move(pty)), thread_([this] { run(); }) {}
  ~ServoBusThread() {
    stop_ = true;
    thread_.join();
  }

 private:
  void run() {
    const std::array<std::uint8_t, 2> ids{1, 2};
    DynamixelBusSim bus(ids);
    std::array<std::uint8_t, 512> buf{};
    while (!stop_) {
      const std::size_t n = pty_->read(buf, 5);
      if (n == 0) continue;
      const auto reply = bus.feed(std::span<const std::uint8_t>(buf.data(), n));
      if (!reply.empty()) pty_->write(reply);
    }
  }
  std::unique_ptr<PseudoTerminal> pty_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

using bench::percentile;

void BM_SerialImuLatency(benchmark::State& state) {
  const auto sets = static_cast<int>(state.range(0));
  const fs::path dir = benchDir("latency");
  std::string error;
  auto servoPty = PseudoTerminal::create((dir / "servo").string(), &error);
  auto imuPty = PseudoTerminal::create((dir / "imu").string(), &error);
  if (!servoPty || !imuPty) {
    state.SkipWithError(error.c_str());
    return;
  }
  ServoBusThread servo(std::move(servoPty));
  SerialHandOptions options;
  options.ports = {(dir / "servo").string(), (dir / "imu").string(), 57600, 115200};
  options.safety.requireImu = false;  // frames start only once the measurement does
  SerialHand hand(options);
  if (const std::string e = hand.connect().message; !e.empty()) {
    state.SkipWithError(e.c_str());
    return;
  }
  std::vector<double> latenciesMs;
  for (auto _ : state) {
    std::vector<Clock::time_point> written(static_cast<std::size_t>(sets));
    std::vector<Clock::time_point> arrived(static_cast<std::size_t>(sets));
    std::vector<bool> seen(static_cast<std::size_t>(sets), false);
    std::atomic<bool> done{false};
    std::thread consumer([&] {
      std::vector<Sample> samples;
      while (!done) {
        samples.clear();
        hand.takeSamples(samples);
        const auto now = Clock::now();
        for (const Sample& s : samples) {
          // The set's index rides in the gyro's x word (1 raw count = 2000/32768 deg/s).
          const auto index = std::lround(s.gyroDps.x() * 32768.0 / wit::kAngularVelocityFullScaleDps);
          if (index >= 0 && index < sets) {
            arrived[index] = now;
            seen[index] = true;
          }
        }
        std::this_thread::sleep_for(std::chrono::microseconds(100));
      }
    });
    const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / kRateHz));
    auto next = Clock::now();
    for (int i = 0; i < sets; ++i) {
      std::this_thread::sleep_until(next);
      next += period;
      std::vector<std::uint8_t> bytes;
      const Eigen::Vector3d gyro(i * wit::kAngularVelocityFullScaleDps / 32768.0, 0.0, 0.0);
      for (const auto& f : {wit::encodeAcceleration({0, 0, 1}), wit::encodeAngularVelocity(gyro),
                            wit::encodeAngles({0, 0, 0})}) {
        bytes.insert(bytes.end(), f.begin(), f.end());
      }
      written[i] = Clock::now();
      imuPty->write(bytes);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    done = true;
    consumer.join();
    for (int i = 0; i < sets; ++i) {
      if (seen[i]) {
        latenciesMs.push_back(std::chrono::duration<double, std::milli>(arrived[i] - written[i]).count());
      }
    }
  }
  hand.disconnect();
  state.counters["median_ms"] = percentile(latenciesMs, 0.5);
  state.counters["p99_ms"] = percentile(latenciesMs, 0.99);
  state.counters["max_ms"] = percentile(latenciesMs, 1.0);
  state.counters["received"] = static_cast<double>(latenciesMs.size());
  state.counters["sent"] = static_cast<double>(sets) * static_cast<double>(state.iterations());
  fs::remove_all(dir);
}
BENCHMARK(BM_SerialImuLatency)->Arg(2000)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SerialHandCpu(benchmark::State& state) {
  const char* env = std::getenv("BALLCLOTH_BENCH_CPU_SECONDS");
  const double seconds = env != nullptr ? std::atof(env) : 10.0;
  const fs::path dir = benchDir("cpu");
  BenchOptions bench;
  bench.servoLink = (dir / "servo").string();
  bench.imuLink = (dir / "imu").string();
  bench.imuRateHz = kRateHz;
  // The simulator runs in a child process, so getrusage() can tell its CPU from the hand's.
  const pid_t child = fork();
  if (child == 0) {
    static std::atomic<bool> stop{false};
    signal(SIGTERM, [](int) { stop = true; });
    std::string error;
    auto server = BenchServer::create(bench, &error);
    if (!server) _exit(1);
    server->run(stop);
    _exit(0);
  }
  for (int i = 0; i < 500 && !fs::is_symlink(bench.imuLink); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  SerialHandOptions options;
  options.ports = {bench.servoLink, bench.imuLink, 57600, 115200};
  SerialHand hand(options);
  if (const std::string e = hand.connect().message; !e.empty()) {
    kill(child, SIGTERM);
    waitpid(child, nullptr, 0);
    state.SkipWithError(e.c_str());
    return;
  }
  long samples = 0;
  rusage before{}, after{};
  getrusage(RUSAGE_SELF, &before);
  const auto start = Clock::now();
  for (auto _ : state) {
    std::vector<Sample> out;
    while (Clock::now() - start < std::chrono::duration<double>(seconds)) {
      out.clear();
      samples += static_cast<long>(hand.takeSamples(out));
      std::this_thread::sleep_for(std::chrono::milliseconds(10));  // a 100 Hz consumer, like the GUI
    }
  }
  getrusage(RUSAGE_SELF, &after);
  const double wallS = std::chrono::duration<double>(Clock::now() - start).count();
  hand.disconnect();
  kill(child, SIGTERM);
  waitpid(child, nullptr, 0);
  rusage children{};
  getrusage(RUSAGE_CHILDREN, &children);
  state.counters["hand_cpu_pct"] = 100.0 * (cpuSeconds(after) - cpuSeconds(before)) / wallS;
  state.counters["sim_cpu_pct"] = 100.0 * cpuSeconds(children) / wallS;
  state.counters["samples_per_s"] = static_cast<double>(samples) / wallS;
  state.counters["seconds"] = wallS;
  fs::remove_all(dir);
}
BENCHMARK(BM_SerialHandCpu)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
}  // namespace ballcloth::device
