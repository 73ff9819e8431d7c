#include "device/dynamixel/status_error.h"

#include <array>

namespace ballcloth::device::dxl {

StatusErrorCode statusErrorCode(std::uint8_t errByte) {
  return static_cast<StatusErrorCode>(errByte & 0x7F);
}

bool hasHardwareAlert(std::uint8_t errByte) { return (errByte & kHardwareAlertBit) != 0; }

std::string describeStatusError(std::uint8_t errByte) {
  std::string text;
  switch (statusErrorCode(errByte)) {
    case StatusErrorCode::kNone:
      break;
    case StatusErrorCode::kResultFail:
      text = "result fail: the servo could not process the instruction";
      break;
    case StatusErrorCode::kInstruction:
      text = "instruction error: undefined instruction, or ACTION without REG WRITE";
      break;
    case StatusErrorCode::kCrc:
      text = "CRC error: the servo received a corrupted packet (check wiring and baud rate)";
      break;
    case StatusErrorCode::kDataRange:
      text = "data range error: the value is outside the register's range";
      break;
    case StatusErrorCode::kDataLength:
      text = "data length error: fewer bytes than the register needs";
      break;
    case StatusErrorCode::kDataLimit:
      text = "data limit error: the value exceeds a limit (e.g. outside the position limits)";
      break;
    case StatusErrorCode::kAccess:
      text =
          "access error: read-only register, or an EEPROM register written with torque on (turn "
          "torque off first)";
      break;
    default:
      text = "unknown error number " + std::to_string(errByte & 0x7F);
      break;
  }
  if (hasHardwareAlert(errByte)) {
    if (!text.empty()) text += "; ";
    text += "hardware alert: read Hardware Error Status (70); reboot the servo to clear it";
  }
  return text;
}

std::string describeHardwareError(std::uint8_t status) {
  struct Bit {
    std::uint8_t mask;
    const char* text;
  };
  static constexpr std::array<Bit, 5> kBits{{
      {hardware_error::kInputVoltage,
       "input voltage out of range (check the power supply, 10.0..14.8 V for the XM430)"},
      {hardware_error::kOverheating, "overheating (let it cool, reduce the load)"},
      {hardware_error::kMotorEncoder, "motor encoder fault (the servo needs service)"},
      {hardware_error::kElectricalShock, "electrical shock or motor circuit fault (check wiring)"},
      {hardware_error::kOverload,
       "overload: the load exceeded the servo's torque for too long (check the slider for jams)"},
  }};
  std::string text;
  std::uint8_t known = 0;
  for (const Bit& bit : kBits) {
    known |= bit.mask;
    if (status & bit.mask) {
      if (!text.empty()) text += "; ";
      text += bit.text;
    }
  }
  if (status & ~known) {
    if (!text.empty()) text += "; ";
    text += "unknown hardware error bits 0x" +
            std::string(1, "0123456789ABCDEF"[(status & ~known) >> 4]) +
            std::string(1, "0123456789ABCDEF"[(status & ~known) & 0xF]);
  }
  return text;
}

}  // namespace ballcloth::device::dxl
