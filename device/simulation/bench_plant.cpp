#include "device/simulation/bench_plant.h"

#include <stdexcept>

#include "device/simulation/physics_plant.h"
#include "device/simulation/quasi_static_ball.h"

namespace ballcloth::device {

std::unique_ptr<BallPlant> makeBenchPlant(const model::Params& p, const BenchModel& b,
                                          const ImuModel& imu, const Eigen::Vector2d& zStartMm) {
  if (b.plant == PlantKind::kPhysics) {
    if (imu.rollEfficiency != 1.0 || imu.rollingEfficiency != 1.0) {
      throw std::invalid_argument(
          "physics bench: its spin and roll losses emerge from the contact; the IMU model's "
          "efficiencies must be 1");
    }
    return makePhysicsPlant(p, b.physics, zStartMm);
  }
  return std::make_unique<QuasiStaticBall>(p, imu.rollEfficiency, imu.rollingEfficiency, zStartMm);
}

}  // namespace ballcloth::device
