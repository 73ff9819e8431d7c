// What a SimulatedHand (simulated_hand.h) is built from, in a header of its own so that
// hand_factory.h can carry these options without pulling the simulator in.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "device/hand/safety_limits.h"
#include "device/simulation/imu_model.h"
#include "device/simulation/servo_motion.h"
#include "model/params.h"

namespace ballcloth::device {

struct SimulatedHandOptions {
  model::Params params;
  ImuModel imu;
  // Fingertip servos in mm: XM430-like, fast enough to follow anything the default safety allows.
  ServoProfile servo{200.0, 5000.0};
  SafetyConfig safety;
  double imuRateHz = 50.0;  // one Sample per IMU period; 1..1000
  double controlRateHz =
      1000.0;              // servo and ball steps; rounded up to a whole multiple of imuRateHz
  double timeScale = 1.0;  // 0 = as fast as it computes
  std::size_t maxQueuedSamples = 100000;
  std::size_t fastModeLeadSamples = 16;
  bool torqueOnConnect = true;
};

std::optional<std::string> validate(const SimulatedHandOptions& o);

}  // namespace ballcloth::device
