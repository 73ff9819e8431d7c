// The command-line options of the simulated bench (device/simulation/bench_model.h), registered in
// one place for every program that simulates it (ballcloth-cli run and sweep, ballcloth-sim):
//
//   --bench-preset ideal|paper   the starting point ("paper" is a calibrated model, not data)
//   --bench-model FILE           JSON with BenchModel's names, over the preset
//   --spin-efficiency E (alias --rolling-efficiency), --roll-efficiency E, --bench-a MM,
//   --bench-A MM, --bench-R MM, --servo-lag-s S, --backlash-mm MM, --noise-dps D,
//   --gyro-bias-dps X,Y,Z, --acc-noise-g G, --imu-rate-hz HZ   single ingredients, over the preset
//   and the file
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "device/simulation/bench_model.h"

namespace ballcloth::app {

// What the flags wrote; unset means not given.
struct BenchModelCliOptions {
  std::string preset;  // empty: ideal
  std::string file;
  std::optional<double> spinEfficiency;
  std::optional<double> rollEfficiency;
  std::optional<double> a;
  std::optional<double> A;
  std::optional<double> R;
  std::optional<double> servoLagS;
  std::optional<double> backlashMm;
  std::optional<double> noiseDps;
  std::vector<double> gyroBiasDps;  // empty or x, y, z
  std::optional<double> accNoiseG;
  std::optional<double> imuRateHz;
};

void addBenchModelOptions(CLI::App& app, BenchModelCliOptions& o);

// Preset, then file, then single flags; throws std::invalid_argument naming the option.
device::BenchModel resolveBenchModel(const BenchModelCliOptions& o);

// resolveBenchModel() for a hand that is simulated or not: for the bench hand any bench-model
// flag is refused, since the bench is the real one. Returns the model, or the error naming the
// option.
struct BenchModelResolve {
  device::BenchModel model;
  std::string error;  // set when the flags cannot be used
};
BenchModelResolve resolveBenchModelFor(const BenchModelCliOptions& o, bool simulatedHand);

// The flags again as arguments, to hand the same bench to a child process: the preset, then each
// ingredient that differs from it.
std::vector<std::string> benchModelArguments(const device::BenchModel& b);

}  // namespace ballcloth::app
