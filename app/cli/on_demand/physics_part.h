// The physics part of ballcloth-cli (on_demand_part.h): the physics bench (device/simulation/
// physics_plant.h, physics_statics.h), which loads MuJoCo and its libraries (tinyxml2, qhull,
// lodepng, libccd). A run on `--bench-preset physics` loads it when its simulated hand starts the
// plant, `equilibrium --physics` and `fit --physics` when they settle; nothing else does.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "app/cli/on_demand/on_demand_part.h"
#include "device/simulation/ball_plant.h"
#include "device/simulation/physics_settings.h"
#include "device/simulation/physics_statics.h"
#include "model/params.h"

namespace ballcloth::cli {

inline constexpr const char* kPhysicsPartName = "physics";

struct PhysicsPartTable {
  PartHeader header;
  std::unique_ptr<device::BallPlant> (*makePhysicsPlant)(const model::Params& p,
                                                         const device::PhysicsSettings& s,
                                                         const Eigen::Vector2d& zStartMm);
  device::PhysicsStatics (*settlePhysics)(const model::Params& p, const device::PhysicsSettings& s,
                                          const Eigen::Vector2d& z,
                                          const device::PhysicsStaticsOptions& options);
  device::PhysicsFit (*fitPhysicsLinearMap)(const model::Params& p,
                                            const device::PhysicsSettings& s,
                                            const device::PhysicsFitOptions& options,
                                            const model::FitProgressCallback& progress);
};

}  // namespace ballcloth::cli
