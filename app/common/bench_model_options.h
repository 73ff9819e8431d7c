// The command-line options of the simulated bench (device/simulation/bench_model.h), registered in
// one place for every program that simulates it (ballcloth-cli run and sweep, ballcloth-sim):
//
//   --bench-preset ideal|paper|physics   the starting point ("paper" is a calibrated model, not
//                                data; "physics" the physics bench, a model too, not data)
//   --bench-model FILE           JSON with BenchModel's names, over the preset
//   --spin-efficiency E (alias --rolling-efficiency), --roll-efficiency E, --bench-a MM,
//   --bench-A MM, --bench-R MM, --servo-lag-s S, --backlash-mm MM, --noise-dps D,
//   --gyro-bias-dps X,Y,Z, --acc-noise-g G, --imu-rate-hz HZ   single ingredients, over the
//                                preset and the file
//   --physics-lattice-divisions N, --physics-timestep-s S, --physics-solver-iterations N,
//   --physics-sliding-friction MU, --physics-torsional-friction-mm MM, --physics-cloth-mass-kg KG,
//   --physics-node-damping-ns-per-m D, ... (one per setting of physics_settings.h)   the physics
//                                bench's settings, for a physics plant only
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "device/simulation/bench_model.h"

namespace ballcloth::app {

// The physics bench's settings given as flags, one per setting of physicsSettingInfos()
// (--physics-lattice-divisions, --physics-timestep-s, ...: "--physics-" and the JSON key with
// dashes); unset means not given.
struct PhysicsCliOptions {
  // By index into physicsSettingInfos().
  std::vector<std::optional<double>> given =
      std::vector<std::optional<double>>(device::physicsSettingInfos().size());

  // The first flag given, "" when none.
  std::string firstGiven() const;
};

// Registers the --physics-* flags; `what` starts their help ("physics bench").
void addPhysicsOptions(CLI::App& app, PhysicsCliOptions& o, const std::string& what);
// base with the flags given over it; throws std::invalid_argument naming the flag (a value out of
// range, a fraction where a count is needed).
device::PhysicsSettings resolvePhysicsSettings(const PhysicsCliOptions& o,
                                               device::PhysicsSettings base = {});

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
  PhysicsCliOptions physics;  // for a physics plant only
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
