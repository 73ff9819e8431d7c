#include "device/emulators/witmotion_imu_sim.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "device/simulation/bench_plant.h"
#include "device/witmotion/commands.h"
#include "device/witmotion/frame_encoder.h"
#include "model/orientation.h"

namespace ballcloth::device {
namespace {

constexpr double kMaxRateHz = 1000.0;
constexpr double kUnlockWindowS = 10.0;
constexpr double kTemperatureC = 25.0;
constexpr std::size_t kCommandSize = 5;  // FF AA reg lo hi

double checkedRate(double rateHz) {
  if (!(rateHz > 0.0 && rateHz <= kMaxRateHz)) {
    throw std::invalid_argument("IMU output rate must be in (0, 1000] Hz, got " +
                                std::to_string(rateHz));
  }
  return rateHz;
}

Eigen::Vector2d heights(const dxl::FingertipCalibration& c,
                        const std::array<std::int32_t, 2>& ticks) {
  return {c.fingers[0].toMm(ticks[0]), c.fingers[1].toMm(ticks[1])};
}

const dxl::FingertipCalibration& checked(const dxl::FingertipCalibration& c) {
  if (auto problem = dxl::validate(c)) throw std::invalid_argument(*problem);
  return c;
}

}  // namespace

WitmotionImuSim::WitmotionImuSim(const model::Params& params, const ImuModel& imu, double rateHz,
                                 const dxl::FingertipCalibration& calibration,
                                 const BenchModel& bench)
    : ball_(makeBenchPlant(params, bench, imu,
                           heights(checked(calibration), {calibration.fingers[0].zeroTicks,
                                                          calibration.fingers[1].zeroTicks})),
            imu),
      calibration_(calibration),
      rateHz_(checkedRate(rateHz)),
      nextFrameS_(1.0 / rateHz_) {}

void WitmotionImuSim::advance(double dtS, const std::array<std::int32_t, 2>& presentTicks,
                              std::vector<std::uint8_t>& out) {
  if (!(dtS > 0.0)) return;
  tS_ += dtS;
  // A long stall (the host machine paused) would otherwise burst out every missed frame; the
  // sensor samples at its own clock and simply has nothing to say for the gap, so skip ahead.
  if (tS_ - nextFrameS_ > 1.0) nextFrameS_ = tS_;
  while (nextFrameS_ <= tS_ + 1e-12) {
    emitFrameSet(presentTicks, out);
    nextFrameS_ += 1.0 / rateHz_;
  }
}

void WitmotionImuSim::emitFrameSet(const std::array<std::int32_t, 2>& presentTicks,
                                   std::vector<std::uint8_t>& out) {
  const double step = nextFrameS_ - lastStepS_;
  lastStepS_ = nextFrameS_;
  if (step > 0.0 && !ball_.step(step, heights(calibration_, presentTicks))) ++stats_.modelFailures;
  if (ball_.broken()) return;
  // Already in the sensor's frame and on the frame's resolution (ball_simulator.h): encoding
  // changes nothing.
  const ImuReading r = ball_.readImu();
  for (const auto& frame : {wit::encodeAcceleration(r.accG, kTemperatureC),
                            wit::encodeAngularVelocity(r.gyroDps, kTemperatureC),
                            wit::encodeAngles(r.anglesDeg)}) {
    out.insert(out.end(), frame.begin(), frame.end());
  }
  ++stats_.frameSets;
}

void WitmotionImuSim::feed(std::span<const std::uint8_t> bytes) {
  input_.insert(input_.end(), bytes.begin(), bytes.end());
  std::size_t at = 0;
  while (input_.size() - at >= kCommandSize) {
    if (input_[at] != 0xFF || input_[at + 1] != 0xAA) {
      ++at;  // not a command start: skip a byte, as the sensor's receiver does
      continue;
    }
    applyCommand(input_[at + 2], input_[at + 3], input_[at + 4]);
    at += kCommandSize;
  }
  input_.erase(input_.begin(), input_.begin() + static_cast<std::ptrdiff_t>(at));
  // Keep a lone trailing FF or FF AA for the next chunk, nothing older.
  if (input_.size() >= kCommandSize) input_.clear();
}

void WitmotionImuSim::setMountingTiltDeg(double rollDeg, double pitchDeg) {
  ball_.setSensorMounting(
      model::quaternionFromRollPitchYaw(Eigen::Vector3d(rollDeg, pitchDeg, 0.0) * (M_PI / 180.0)));
}

void WitmotionImuSim::applyCommand(std::uint8_t reg, std::uint8_t lo, std::uint8_t hi) {
  ++stats_.commands;
  constexpr std::uint8_t kRegSave = 0x00;
  constexpr std::uint8_t kRegRate = 0x03;
  constexpr std::uint8_t kRegBaud = 0x04;
  constexpr std::uint8_t kRegUnlock = 0x69;
  if (reg == kRegUnlock && lo == 0x88 && hi == 0xB5) {
    unlockedUntilS_ = tS_ + kUnlockWindowS;
    return;
  }
  if (tS_ > unlockedUntilS_) {
    ++stats_.refusedWrites;
    return;
  }
  if (reg == kRegSave && lo == 0 && hi == 0) {
    ++stats_.saves;
    if (pendingBaud_ != 0) baud_ = pendingBaud_;
    pendingBaud_ = 0;
    return;
  }
  if (reg == kRegBaud && hi == 0) {
    for (int b : wit::commonBauds()) {
      if (wit::baudCommand(b)->at(3) == lo) pendingBaud_ = b;
    }
    return;
  }
  if (reg == kRegRate && hi == 0) {
    for (auto rate : {wit::OutputRate::k10Hz, wit::OutputRate::k50Hz, wit::OutputRate::k100Hz,
                      wit::OutputRate::k200Hz}) {
      if (static_cast<std::uint8_t>(rate) == lo) {
        rateHz_ = wit::hz(rate);
        nextFrameS_ = std::min(nextFrameS_, tS_ + 1.0 / rateHz_);
      }
    }
  }
}

}  // namespace ballcloth::device
