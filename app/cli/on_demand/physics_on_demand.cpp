// ballcloth-cli's physics bench: device/simulation's makePhysicsPlant(), settlePhysics() and
// fitPhysicsLinearMap(), reached through the physics part (physics_part.h) so that MuJoCo and its
// libraries load only when a command runs, settles or fits on the physics bench. Only the program
// links this file, in place of physics_plant.cpp's and physics_statics.cpp's definitions (as
// fit_on_demand.cpp stands in for linear_map.cpp).
#include <stdexcept>

#include "app/cli/on_demand/physics_part.h"
#include "device/simulation/physics_plant.h"

namespace ballcloth::device {

namespace {

// A missing part is a broken installation, not an answer of the physics: it throws, and the
// command ends with the loader's reason.
const cli::PhysicsPartTable& physicsPart() {
  const cli::Part<cli::PhysicsPartTable> part =
      cli::part<cli::PhysicsPartTable>(cli::kPhysicsPartName);
  if (part.table == nullptr) throw std::runtime_error(part.error);
  return *part.table;
}

}  // namespace

std::unique_ptr<BallPlant> makePhysicsPlant(const model::Params& p, const PhysicsSettings& s,
                                            const Eigen::Vector2d& zStartMm) {
  return physicsPart().makePhysicsPlant(p, s, zStartMm);
}

PhysicsStatics settlePhysics(const model::Params& p, const PhysicsSettings& s,
                             const Eigen::Vector2d& z, const PhysicsStaticsOptions& options) {
  return physicsPart().settlePhysics(p, s, z, options);
}

PhysicsFit fitPhysicsLinearMap(const model::Params& p, const PhysicsSettings& s,
                               const PhysicsFitOptions& options,
                               const model::FitProgressCallback& progress) {
  return physicsPart().fitPhysicsLinearMap(p, s, options, progress);
}

}  // namespace ballcloth::device
