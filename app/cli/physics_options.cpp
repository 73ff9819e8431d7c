#include "app/cli/physics_options.h"

#include <stdexcept>

#include "app/cli/command.h"

namespace ballcloth::cli {

void addPhysicsCommandOptions(CLI::App& sub, PhysicsCommandOptions& o) {
  sub.add_flag("--physics", o.on,
               "settle the ball on the physics bench (MuJoCo's ball on a lattice cloth, "
               "docs/model.md): a model, not data");
  std::string presets;
  for (const char* name : device::physicsPresetNames()) {
    presets += (presets.empty() ? "" : "|") + std::string(name);
  }
  sub.add_option("--physics-preset", o.preset,
                 "with --physics: the settings to start from, " + presets)
      ->capture_default_str();
  app::addPhysicsOptions(sub, o.settings, "with --physics");
}

device::PhysicsSettings resolvePhysicsCommand(const PhysicsCommandOptions& o) {
  const auto base = device::physicsPreset(o.preset);
  if (!base) {
    throw std::invalid_argument("--physics-preset: unknown preset \"" + o.preset + "\"");
  }
  if (!o.on) {
    if (o.preset != "default") throw std::invalid_argument("--physics-preset needs --physics");
    if (const std::string flag = o.settings.firstGiven(); !flag.empty()) {
      throw std::invalid_argument(flag + " needs --physics");
    }
  }
  return app::resolvePhysicsSettings(o.settings, *base);
}

int exitStatus(const device::PhysicsFailure& f) {
  using device::PhysicsFailureKind;
  switch (f.kind) {
    case PhysicsFailureKind::kInvalidParams:
    case PhysicsFailureKind::kInvalidSettings:
    case PhysicsFailureKind::kInvalidStep:
      return kExitUsage;
    case PhysicsFailureKind::kNoStartEquilibrium:
    case PhysicsFailureKind::kBallOffCloth:
      return kExitNoEquilibrium;
    default:
      return kExitFailure;
  }
}

}  // namespace ballcloth::cli
