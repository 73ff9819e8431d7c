// What a SimulatedHand (simulated_hand.h) is built from, in a header of its own so that
// hand_factory.h can carry these options without pulling the simulator in.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "device/hand/safety_limits.h"
#include "device/simulation/bench_model.h"
#include "device/simulation/imu_model.h"
#include "device/simulation/servo_motion.h"
#include "model/params.h"

namespace ballcloth::device {

// The bench model (device/simulation/bench_model.h) is spread over these options by
// applyBenchModel(): its spin and roll efficiency, gyro noise and bias go to imu, its IMU rate to
// imuRateHz, and what only the hand uses (the bench's own a, A, R, the servo lag and backlash, and
// the preset's name) stays in bench. benchModelOf() gathers them back, as the session records them.
struct SimulatedHandOptions {
  model::Params params;  // the planner's geometry; the ball uses benchParams(params, bench)
  ImuModel imu;
  BenchModel bench;  // read for a, A, R, servoLagS, backlashMm and preset only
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

// Sets every part of o that the bench model describes (does not validate).
void applyBenchModel(const BenchModel& b, SimulatedHandOptions& o);
// The bench model o simulates. Its preset gets "+overrides" when imu or imuRateHz were changed
// since applyBenchModel().
BenchModel benchModelOf(const SimulatedHandOptions& o);

}  // namespace ballcloth::device
