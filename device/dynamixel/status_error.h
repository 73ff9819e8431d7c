// Decoding of the status packet's ERR byte and of the Hardware Error Status register (70) into
// messages for a person (docs/hardware.md 3.5; ROBOTIS e-Manual, Protocol 2.0 "Error" and X-series
// "Hardware Error Status").
#pragma once

#include <cstdint>
#include <string>

namespace ballcloth::device::dxl {

// ERR bit 7: the servo has a hardware alert; read Hardware Error Status.
inline constexpr std::uint8_t kHardwareAlertBit = 0x80;
// ERR bits 0..6 hold an error number.
enum class StatusErrorCode : std::uint8_t {
  kNone = 0,
  kResultFail = 1,
  kInstruction = 2,
  kCrc = 3,
  kDataRange = 4,
  kDataLength = 5,
  kDataLimit = 6,
  kAccess = 7,
};

StatusErrorCode statusErrorCode(std::uint8_t errByte);
bool hasHardwareAlert(std::uint8_t errByte);

// "data range error: the value is outside the register's range" (+ "; hardware alert: read
// Hardware Error Status" when bit 7 is set); empty for 0.
std::string describeStatusError(std::uint8_t errByte);

// Hardware Error Status bits (X series).
namespace hardware_error {
inline constexpr std::uint8_t kInputVoltage = 0x01;
inline constexpr std::uint8_t kOverheating = 0x04;
inline constexpr std::uint8_t kMotorEncoder = 0x08;
inline constexpr std::uint8_t kElectricalShock = 0x10;
inline constexpr std::uint8_t kOverload = 0x20;
}  // namespace hardware_error

// Every set bit named with what to do, joined by "; "; empty for 0.
std::string describeHardwareError(std::uint8_t status);

}  // namespace ballcloth::device::dxl
