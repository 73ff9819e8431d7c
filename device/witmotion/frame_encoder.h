// Encoding of WitMotion frames (frame.h), the inverse of FrameParser: used by ballcloth-sim's IMU
// and the tests. Values beyond the full scale saturate at the int16 limits, as the sensor does.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "device/witmotion/frame.h"

namespace ballcloth::device::wit {

using FrameBytes = std::array<std::uint8_t, kFrameSize>;

FrameBytes encodeFrame(std::uint8_t type, const std::array<std::int16_t, 4>& raw);
FrameBytes encodeAcceleration(const Eigen::Vector3d& accG, double temperatureC = 25.0);
FrameBytes encodeAngularVelocity(const Eigen::Vector3d& gyroDps, double temperatureC = 25.0);
// fourth: the 4th word of an angle frame (device version on newer firmware).
FrameBytes encodeAngles(const Eigen::Vector3d& anglesDeg, std::int16_t fourth = 0);

// Nearest raw value of value at fullScale (raw 32768 = fullScale), saturated to int16.
std::int16_t toRaw(double value, double fullScale);

}  // namespace ballcloth::device::wit
