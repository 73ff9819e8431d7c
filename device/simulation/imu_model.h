// ImuModel: how the simulated ball and the IMU inside it depart from the model's ideal rolling (roll
// and spin efficiency, noise, bias, latency; docs/model.md, "The simulated bench"). Its own header so that hand options can hold one without
// pulling in the ball simulator (ball_simulator.h).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>

namespace ballcloth::device {

struct ImuModel {
  // Spin efficiency eta in (0, 1]: the ball's spin about the vertical is eta times the spin that
  // its real rolling implies (BenchModel::spinEfficiency, --spin-efficiency; the older name is
  // kept).
  double rollingEfficiency = 1.0;
  // Roll efficiency in (0, 1]: the ball's rotation about the horizontal axes is this fraction of
  // what the contact point's motion implies (micro-slip; BenchModel::rollEfficiency).
  double rollEfficiency = 1.0;
  double gyroNoiseDps = 0.0;       // standard deviation per axis, deg/s
  Eigen::Vector3d gyroBiasDps{0, 0, 0};
  double accNoiseG = 0.0;  // standard deviation per axis, g
  double latencyS = 0.0;   // >= 0
  std::uint64_t seed = 1;
};

std::optional<std::string> validate(const ImuModel& m);

}  // namespace ballcloth::device
