#include "device/witmotion/frame_encoder.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ballcloth::device::wit {

std::int16_t toRaw(double value, double fullScale) {
  const double raw = std::round(value / fullScale * 32768.0);
  if (!(raw == raw)) return 0;  // NaN
  return static_cast<std::int16_t>(std::clamp(raw, double{std::numeric_limits<std::int16_t>::min()},
                                              double{std::numeric_limits<std::int16_t>::max()}));
}

FrameBytes encodeFrame(std::uint8_t type, const std::array<std::int16_t, 4>& raw) {
  FrameBytes f{};
  f[0] = kFrameStart;
  f[1] = type;
  for (std::size_t i = 0; i < 4; ++i) {
    const auto word = static_cast<std::uint16_t>(raw[i]);
    f[2 + 2 * i] = static_cast<std::uint8_t>(word & 0xFF);
    f[3 + 2 * i] = static_cast<std::uint8_t>(word >> 8);
  }
  f[kFrameSize - 1] = checksum(f.data(), kFrameSize - 1);
  return f;
}

namespace {

FrameBytes encodeVector(std::uint8_t type, const Eigen::Vector3d& v, std::int16_t fourth) {
  const double scale = fullScale(type);
  return encodeFrame(type, {toRaw(v.x(), scale), toRaw(v.y(), scale), toRaw(v.z(), scale), fourth});
}

}  // namespace

FrameBytes encodeAcceleration(const Eigen::Vector3d& accG, double temperatureC) {
  return encodeVector(frame_type::kAcceleration, accG, toRaw(temperatureC, 327.68));
}

FrameBytes encodeAngularVelocity(const Eigen::Vector3d& gyroDps, double temperatureC) {
  return encodeVector(frame_type::kAngularVelocity, gyroDps, toRaw(temperatureC, 327.68));
}

FrameBytes encodeAngles(const Eigen::Vector3d& anglesDeg, std::int16_t fourth) {
  return encodeVector(frame_type::kAngle, anglesDeg, fourth);
}

}  // namespace ballcloth::device::wit
