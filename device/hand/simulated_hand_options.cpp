#include "device/hand/simulated_hand_options.h"

namespace ballcloth::device {

void applyBenchModel(const BenchModel& b, SimulatedHandOptions& o) {
  o.bench = b;
  applyToImu(b, o.imu);
  o.imuRateHz = b.imuRateHz;
}

BenchModel benchModelOf(const SimulatedHandOptions& o) {
  BenchModel b = o.bench;
  const bool changed = b.spinEfficiency != o.imu.rollingEfficiency ||
                       b.rollEfficiency != o.imu.rollEfficiency ||
                       b.gyroNoiseDps != o.imu.gyroNoiseDps || b.gyroBiasDps != o.imu.gyroBiasDps ||
                       b.accNoiseG != o.imu.accNoiseG || b.imuRateHz != o.imuRateHz;
  b.spinEfficiency = o.imu.rollingEfficiency;
  b.rollEfficiency = o.imu.rollEfficiency;
  b.gyroNoiseDps = o.imu.gyroNoiseDps;
  b.gyroBiasDps = o.imu.gyroBiasDps;
  b.accNoiseG = o.imu.accNoiseG;
  b.imuRateHz = o.imuRateHz;
  if (changed && b.preset.find("+overrides") == std::string::npos) b.preset += "+overrides";
  return b;
}

}  // namespace ballcloth::device
