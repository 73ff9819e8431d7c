// ballcloth-sim's command line: the two links, the emulated servos' IDs and baud, the simulated
// bench's model (app/common/bench_model_options.h), the IMU's baud and mounting tilt and the
// geometry, parsed into the BenchServer's options (device/emulators/bench_server.h).
#pragma once

#include <memory>
#include <optional>
#include <ostream>
#include <vector>

#include "app/common/bench_model_options.h"
#include "device/emulators/bench_server.h"

namespace ballcloth::sim {

// What the options write, before the bench model is resolved.
struct SimArguments {
  device::BenchOptions options;
  app::BenchModelCliOptions bench;
  std::vector<int> servoIds{1, 2};
  std::vector<double> mountDeg;
};

// The command line, every option bound to `into`; for parseSimCommandLine() and for tests that
// walk the options.
std::unique_ptr<CLI::App> makeSimCommandLine(SimArguments& into);

// Parses argv (argv[0] is the program) into the bench's options. Returns the exit status when the
// program should end here: 0 after --help or --version (printed on out), 2 for a bad command line
// (the message on err); nullopt when the bench should start with `bench`.
std::optional<int> parseSimCommandLine(int argc, const char* const* argv,
                                       device::BenchOptions& bench, std::vector<int>& servoIds,
                                       std::ostream& out, std::ostream& err);

}  // namespace ballcloth::sim
