#include "device/witmotion/frame.h"

namespace ballcloth::device::wit {

double fullScale(std::uint8_t type) {
  switch (type) {
    case frame_type::kAcceleration:
      return kAccelerationFullScaleG;
    case frame_type::kAngularVelocity:
      return kAngularVelocityFullScaleDps;
    case frame_type::kAngle:
      return kAngleFullScaleDeg;
    default:
      return 0.0;
  }
}

Eigen::Vector3d Frame::vector() const {
  const double scale = fullScale(type) / 32768.0;
  return Eigen::Vector3d(raw[0], raw[1], raw[2]) * scale;
}

std::uint8_t checksum(const std::uint8_t* bytes, std::size_t count) {
  unsigned sum = 0;
  for (std::size_t i = 0; i < count; ++i) sum += bytes[i];
  return static_cast<std::uint8_t>(sum & 0xFF);
}

}  // namespace ballcloth::device::wit
