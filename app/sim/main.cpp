// ballcloth-sim: the bench on pseudo-terminals. Parses options, builds a BenchServer
// (device/emulators/) and serves until SIGINT or SIGTERM; the links are removed on the way out.
#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/common/bench_model_options.h"
#include "ballcloth_version.h"
#include "device/dynamixel/x_series_bauds.h"
#include "device/emulators/bench_server.h"
#include "device/hand/thread_priority.h"

namespace {

std::atomic<bool> gStop{false};

extern "C" void onSignal(int) { gStop.store(true); }

}  // namespace

int main(int argc, char** argv) {
  using ballcloth::device::BenchOptions;
  using ballcloth::device::BenchServer;

  BenchOptions options;
  ballcloth::app::BenchModelCliOptions benchOptions;
  std::vector<int> servoIds{1, 2};
  CLI::App app{
      "ballcloth-sim: two Dynamixel XM430-W210 servos and a WitMotion IMU on "
      "pseudo-terminals, driven by the ball-on-cloth model"};
  app.set_version_flag("--version", std::string("ballcloth-sim ") + ballcloth::kVersion);
  app.add_option("--servo-link", options.servoLink, "path of the symlink to the servo bus pty")
      ->required();
  app.add_option("--imu-link", options.imuLink, "path of the symlink to the IMU pty")->required();
  app.add_option("--servo-ids", servoIds,
                 "IDs of the emulated servos, comma-separated; the first two are the fingers; a "
                 "repeated ID puts two servos on one ID (the fault a scan reports)")
      ->delimiter(',')
      ->capture_default_str()
      ->check(CLI::Range(0, 252));
  app.add_option("--servo-baud", options.servoBaud,
                 "the baud every servo listens at when the bench starts (its Baud Rate register)")
      ->capture_default_str()
      ->check(CLI::IsMember(std::vector<int>(ballcloth::device::dxl::kXSeriesBauds.begin(),
                                             ballcloth::device::dxl::kXSeriesBauds.end())));
  ballcloth::app::addBenchModelOptions(app, benchOptions);
  std::vector<double> mountDeg;
  app.add_option("--imu-baud", options.imuBaud,
                 "the IMU's baud rate at start; the host's `imu set-baud` moves it")
      ->capture_default_str()
      ->check(CLI::IsMember({4800, 9600, 19200, 38400, 57600, 115200, 230400}));
  app.add_option("--imu-mount-deg", mountDeg,
                 "the IMU's mounting tilt in the ball, ROLL,PITCH deg (shown by `imu level`)")
      ->delimiter(',')
      ->expected(2);
  app.add_option("--a", options.params.a, "fingertip triangle side, mm")->capture_default_str();
  app.add_option("--A", options.params.A, "cloth triangle side, mm")->capture_default_str();
  app.add_option("--R", options.params.R, "ball radius, mm")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    options.bench = ballcloth::app::resolveBenchModel(benchOptions);
  } catch (const std::invalid_argument& e) {
    std::cerr << "ballcloth-sim: " << e.what() << "\n";
    return 2;
  }
  ballcloth::device::applyToImu(options.bench, options.imu);
  options.imuRateHz = options.bench.imuRateHz;
  if (mountDeg.size() == 2) options.imuMountingTiltDeg = {mountDeg[0], mountDeg[1]};
  options.servoIds.assign(servoIds.begin(), servoIds.end());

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
  // busy PC does not make the emulated bench late (device/hand/thread_priority.h).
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
