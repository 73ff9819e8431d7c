// WitMotion 6-axis standard protocol frames (WT61 / JY61 / JY901; docs/hardware.md 6.1):
//
//   55 | TYPE | D1L D1H D2L D2H D3L D3H D4L D4H | SUM      SUM = low byte of bytes 0..9
//
// values int16 little-endian. Scales: acceleration raw/32768*16 g, angular velocity
// raw/32768*2000 deg/s, angle raw/32768*180 deg; the 4th word of 0x51/0x52 is the temperature in
// 1/100 degC.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

namespace ballcloth::device::wit {

inline constexpr std::uint8_t kFrameStart = 0x55;
inline constexpr std::size_t kFrameSize = 11;

namespace frame_type {
inline constexpr std::uint8_t kAcceleration = 0x51;
inline constexpr std::uint8_t kAngularVelocity = 0x52;
inline constexpr std::uint8_t kAngle = 0x53;
}  // namespace frame_type

inline constexpr double kAccelerationFullScaleG = 16.0;
inline constexpr double kAngularVelocityFullScaleDps = 2000.0;
inline constexpr double kAngleFullScaleDeg = 180.0;

// One checksum-valid frame, as received. Types other than 0x51..0x53 (time, magnetometer, ...) are
// passed through unscaled.
struct Frame {
  std::uint8_t type = 0;
  std::array<std::int16_t, 4> raw{};

  // The first three words in the unit of type (g, deg/s or deg); zero for other types.
  Eigen::Vector3d vector() const;
  // The 4th word in degC for 0x51/0x52.
  double temperatureC() const { return raw[3] / 100.0; }
};

// The full scale (value of raw 32768) of type, or 0 for types without a known scale.
double fullScale(std::uint8_t type);

// Low byte of the sum of bytes.
std::uint8_t checksum(const std::uint8_t* bytes, std::size_t count);

}  // namespace ballcloth::device::wit
