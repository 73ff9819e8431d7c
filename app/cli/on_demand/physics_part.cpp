// The physics part itself, ballcloth-cli-physics.so: the physics bench's own functions
// (device/simulation/physics_plant.cpp, physics_statics.cpp with MuJoCo), behind the table that
// physics_on_demand.cpp calls.
#include "app/cli/on_demand/physics_part.h"

#include "ballcloth_version.h"
#include "device/simulation/physics_plant.h"

namespace {

const ballcloth::cli::PhysicsPartTable kTable = {{ballcloth::kVersion},
                                                 &ballcloth::device::makePhysicsPlant,
                                                 &ballcloth::device::settlePhysics,
                                                 &ballcloth::device::fitPhysicsLinearMap};

}  // namespace

extern "C" const ballcloth::cli::PartHeader* ballcloth_cli_physics_part() {
  return &kTable.header;
}
