// Control table of the Dynamixel X series (docs/hardware.md 4; ROBOTIS e-Manual, XM430-W210): the
// registers ballcloth uses, as address + size. Addresses below 64 are EEPROM, writable only with
// torque off.
#pragma once

#include <cstdint>

namespace ballcloth::device::dxl {

struct Register {
  std::uint16_t address;
  std::uint8_t size;  // bytes, little-endian
};

namespace reg {
inline constexpr Register kModelNumber{0, 2};
inline constexpr Register kFirmwareVersion{6, 1};
inline constexpr Register kId{7, 1};
inline constexpr Register kBaudRate{8, 1};
inline constexpr Register kReturnDelayTime{9, 1};
inline constexpr Register kOperatingMode{11, 1};
inline constexpr Register kMaxPositionLimit{48, 4};
inline constexpr Register kMinPositionLimit{52, 4};
inline constexpr Register kTorqueEnable{64, 1};
inline constexpr Register kStatusReturnLevel{68, 1};
inline constexpr Register kHardwareErrorStatus{70, 1};
inline constexpr Register kProfileAcceleration{108, 4};
inline constexpr Register kProfileVelocity{112, 4};
inline constexpr Register kGoalPosition{116, 4};
inline constexpr Register kMoving{122, 1};
inline constexpr Register kPresentPosition{132, 4};
inline constexpr Register kPresentTemperature{146, 1};
}  // namespace reg

inline constexpr std::uint16_t kEepromEnd = 64;  // addresses < 64 need torque off
inline constexpr std::uint16_t kXm430W210ModelNumber = 1030;
inline constexpr std::int32_t kTicksPerTurn = 4096;
inline constexpr std::int32_t kMaxPositionTicks = 4095;
inline constexpr double kDegPerTick = 0.088;
inline constexpr double kProfileVelocityRpmPerUnit = 0.229;
inline constexpr std::uint8_t kOperatingModePosition = 3;

// Baud Rate register values.
namespace baud_code {
inline constexpr std::uint8_t k9600 = 0;
inline constexpr std::uint8_t k57600 = 1;  // factory default
inline constexpr std::uint8_t k115200 = 2;
inline constexpr std::uint8_t k1M = 3;
inline constexpr std::uint8_t k2M = 4;
inline constexpr std::uint8_t k3M = 5;
inline constexpr std::uint8_t k4M = 6;
inline constexpr std::uint8_t k4_5M = 7;
}  // namespace baud_code
inline constexpr int kDefaultBaud = 57600;

// The bit rate for a Baud Rate register value, or -1 when the code is not one of the above.
int baudFromCode(std::uint8_t code);
// The Baud Rate register value for a bit rate, or -1 when the X series has no such rate.
int codeFromBaud(int baud);

}  // namespace ballcloth::device::dxl
