#include "app/sim/sim_command_line.h"

#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>

#include "app/common/numeric_options.h"
#include "ballcloth_version.h"
#include "device/dynamixel/x_series_bauds.h"

namespace ballcloth::sim {

std::unique_ptr<CLI::App> makeSimCommandLine(SimArguments& into) {
  device::BenchOptions& options = into.options;
  auto app = std::make_unique<CLI::App>(
      "ballcloth-sim: two Dynamixel XM430-W210 servos and a WitMotion IMU on pseudo-terminals, "
      "driven by the ball-on-cloth model");
  app->set_version_flag("--version", std::string("ballcloth-sim ") + kVersion);
  app->add_option("--servo-link", options.servoLink, "path of the symlink to the servo bus pty")
      ->required();
  app->add_option("--imu-link", options.imuLink, "path of the symlink to the IMU pty")->required();
  app->add_option("--servo-ids", into.servoIds,
                  "IDs of the emulated servos, comma-separated; the first two are the fingers; a "
                  "repeated ID puts two servos on one ID (the fault a scan reports)")
      ->delimiter(',')
      ->capture_default_str()
      ->check(app::inRange(0, 252));
  app->add_option("--servo-baud", options.servoBaud,
                  "the baud every servo listens at when the bench starts (its Baud Rate register)")
      ->capture_default_str()
      ->check(CLI::IsMember(
          std::vector<int>(device::dxl::kXSeriesBauds.begin(), device::dxl::kXSeriesBauds.end())));
  app::addBenchModelOptions(*app, into.bench);
  app->add_option("--imu-baud", options.imuBaud,
                  "the IMU's baud rate at start; the host's `imu set-baud` moves it")
      ->capture_default_str()
      ->check(CLI::IsMember({4800, 9600, 19200, 38400, 57600, 115200, 230400}));
  app->add_option("--imu-mount-deg", into.mountDeg,
                  "the IMU's mounting tilt in the ball, ROLL,PITCH deg (shown by `imu level`)")
      ->delimiter(',')
      ->expected(2);
  app->add_option("--a", options.params.a, "fingertip triangle side, mm")->capture_default_str();
  app->add_option("--A", options.params.A, "cloth triangle side, mm")->capture_default_str();
  app->add_option("--R", options.params.R, "ball radius, mm")->capture_default_str();
  app::refuseNonFiniteNumbers(*app);
  return app;
}

std::optional<int> parseSimCommandLine(int argc, const char* const* argv,
                                       device::BenchOptions& bench, std::vector<int>& servoIds,
                                       std::ostream& out, std::ostream& err) {
  SimArguments a;
  const std::unique_ptr<CLI::App> app = makeSimCommandLine(a);
  try {
    app->parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version end with status 0; a bad command line with 2, as for ballcloth-cli.
    const int status = app->exit(e, out, err);
    return status == 0 ? 0 : 2;
  }
  try {
    a.options.bench = app::resolveBenchModel(a.bench);
  } catch (const std::invalid_argument& e) {
    err << "ballcloth-sim: " << e.what() << "\n";
    return 2;
  }
  device::applyToImu(a.options.bench, a.options.imu);
  a.options.imuRateHz = a.options.bench.imuRateHz;
  if (a.mountDeg.size() == 2) a.options.imuMountingTiltDeg = {a.mountDeg[0], a.mountDeg[1]};
  a.options.servoIds.assign(a.servoIds.begin(), a.servoIds.end());
  bench = a.options;
  servoIds = a.servoIds;
  return std::nullopt;
}

}  // namespace ballcloth::sim
