// ImuModel: how the simulated IMU inside the ball departs from the model's ideal rolling (rolling
// efficiency, noise, bias, latency). Its own header so that hand options can hold one without
// pulling in the ball simulator (ball_simulator.h).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>

namespace ballcloth::device {

struct ImuModel {
  double rollingEfficiency = 1.0;  // eta in (0, 1]
  double gyroNoiseDps = 0.0;       // standard deviation per axis, deg/s
  Eigen::Vector3d gyroBiasDps{0, 0, 0};
  double accNoiseG = 0.0;  // standard deviation per axis, g
  double latencyS = 0.0;   // >= 0
  std::uint64_t seed = 1;
};

std::optional<std::string> validate(const ImuModel& m);

}  // namespace ballcloth::device
