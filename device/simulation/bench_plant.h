// The plant a bench model simulates (bench_model.h): the quasi-static ball with the model's spin
// and roll efficiencies, or the physics bench with its settings. The simulated hand and
// ballcloth-sim's IMU both build their ball through it, so they run the same plant.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "device/simulation/ball_plant.h"
#include "device/simulation/bench_model.h"
#include "device/simulation/imu_model.h"
#include "model/params.h"

namespace ballcloth::device {

// The plant of bench model b on the bench's own geometry p (benchParams()), at rest at fingertip
// heights zStartMm; the quasi-static plant takes its efficiencies from imu (applyToImu()). Throws
// NoStartEquilibrium (quasi_static_ball.h) when the cloth cannot hold the ball there,
// PhysicsStartFailure (physics_plant.h) when the physics bench cannot start, and
// std::invalid_argument for an invalid model.
std::unique_ptr<BallPlant> makeBenchPlant(
    const model::Params& p, const BenchModel& b, const ImuModel& imu,
    const Eigen::Vector2d& zStartMm = Eigen::Vector2d::Zero());

}  // namespace ballcloth::device
