// ballcloth-sim: the bench on pseudo-terminals. Parses options (sim_command_line.h), builds a
// BenchServer (device/emulators/) and serves until SIGINT or SIGTERM; the links are removed on the
// way out.
#include <atomic>
#include <csignal>
#include <iostream>
#include <string>
#include <vector>

#include "app/sim/sim_command_line.h"
#include "device/common/thread_priority.h"
#include "device/emulators/bench_server.h"

namespace {

std::atomic<bool> gStop{false};

extern "C" void onSignal(int) { gStop.store(true); }

}  // namespace

int main(int argc, char** argv) {
  using ballcloth::device::BenchOptions;
  using ballcloth::device::BenchServer;

  BenchOptions options;
  std::vector<int> servoIds;
  if (const auto status = ballcloth::sim::parseSimCommandLine(argc, argv, options, servoIds,
                                                              std::cout, std::cerr)) {
    return *status;
  }

  std::string error;
  auto server = BenchServer::create(options, &error);
  if (!server) {
    std::cerr << "ballcloth-sim: " << error << "\n";
    return 1;
  }
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  std::signal(SIGPIPE, SIG_IGN);

  std::string idList;
  for (int id : servoIds) idList += (idList.empty() ? "" : ",") + std::to_string(id);
  std::cout << "ballcloth-sim: servos (ids " << idList << ", at " << options.servoBaud
            << " baud) on " << server->servoPort().linkPath() << " -> "
            << server->servoPort().slavePath() << "; IMU at " << options.imuRateHz << " Hz, "
            << options.imuBaud << " baud on " << server->imuPort().linkPath() << " -> "
            << server->imuPort().slavePath() << "; bench model " << options.bench.preset
            << (options.bench.preset.rfind("paper", 0) == 0 ? " (a calibrated model, not data)"
                                                            : "")
            << (options.bench.plant == ballcloth::device::PlantKind::kPhysics
                    ? " (a physics bench: a model, not data)"
                    : "")
            << std::endl;
  // The bench loop answers the servos and paces the IMU: ahead of ordinary work when allowed, so a
  // busy PC does not make the emulated bench late (device/common/thread_priority.h).
  if (!ballcloth::device::raiseToRealtimePriority(10)) {
    std::cout << "ballcloth-sim: running at normal priority (no permission for real-time); a busy "
                 "machine can delay the bench"
              << std::endl;
  }
  server->run(gStop);
  const std::string failure = server->plantFailure();
  if (!failure.empty()) std::cerr << "ballcloth-sim: the bench stopped: " << failure << "\n";
  const auto c = server->counters();
  std::cout << "ballcloth-sim: stopped; " << c.bus.instructions << " instructions, "
            << c.bus.crcErrors << " CRC errors, " << c.busParser.discardedBytes
            << " garbage bytes on the servo bus; " << c.imu.frameSets << " IMU frame sets ("
            << c.droppedImuFrameSets << " with no client)" << std::endl;
  return failure.empty() ? 0 : 1;
}
