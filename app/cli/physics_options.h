// The options `equilibrium --physics` and `fit --physics` share: the physics bench's preset
// (default, fine, coarse) and its --physics-* settings over it, and the exit status of a physics
// failure. A physics bench is a model, not data: what these commands print is what the simulation
// predicts.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "app/common/bench_model_options.h"
#include "device/simulation/physics_ball.h"
#include "device/simulation/physics_settings.h"

namespace ballcloth::cli {

struct PhysicsCommandOptions {
  bool on = false;  // --physics
  std::string preset = "default";
  app::PhysicsCliOptions settings;
};

// Adds --physics, --physics-preset and the --physics-* settings.
void addPhysicsCommandOptions(CLI::App& sub, PhysicsCommandOptions& o);

// The preset with the flags over it; throws std::invalid_argument naming the option. Any physics
// option without --physics is refused the same way.
device::PhysicsSettings resolvePhysicsCommand(const PhysicsCommandOptions& o);

// kExitUsage for settings or params at fault, kExitNoEquilibrium when the quasi-static model has
// no start there (or the ball leaves the cloth), kExitFailure for the rest.
int exitStatus(const device::PhysicsFailure& f);

// Said under every physics figure.
inline constexpr const char* kPhysicsNote =
    "a physics bench (MuJoCo's ball on a lattice cloth) is a model, not data";

}  // namespace ballcloth::cli
