#include "device/dynamixel/xm430_control_table.h"

#include <array>

namespace ballcloth::device::xm430 {
namespace {

using A = Access;
constexpr std::int64_t kI32Min = -2147483648LL;
constexpr std::int64_t kI32Max = 2147483647LL;

// Ranges are the e-Manual's; read-only fields carry their full type range.
constexpr std::array<Field, 52> kFields{{
    {0, 2, A::kReadOnly, dxl::kXm430W210ModelNumber, 0, 65535, "Model Number", "", 1},
    {2, 4, A::kReadOnly, 0, kI32Min, kI32Max, "Model Information", "", 1},
    {6, 1, A::kReadOnly, kFirmwareVersion, 0, 255, "Firmware Version", "", 1},
    {7, 1, A::kEeprom, 1, 0, 252, "ID", "", 1},
    {8, 1, A::kEeprom, 1, 0, 7, "Baud Rate", "", 1},  // a code: dxl::baudFromCode
    {9, 1, A::kEeprom, 250, 0, 254, "Return Delay Time", "us", 2},
    {10, 1, A::kEeprom, 0, 0, 13, "Drive Mode", "", 1},
    {11, 1, A::kEeprom, 3, 0, 16, "Operating Mode", "", 1},  // 3 = position
    {12, 1, A::kEeprom, 255, 0, 255, "Secondary ID", "", 1},
    {13, 1, A::kEeprom, 2, 1, 2, "Protocol Type", "", 1},
    {20, 4, A::kEeprom, 0, -1044479, 1044479, "Homing Offset", "deg", 0.088},
    {24, 4, A::kEeprom, 10, 0, 1023, "Moving Threshold", "rpm", 0.229},
    {31, 1, A::kEeprom, 80, 0, 100, "Temperature Limit", "degC", 1},
    {32, 2, A::kEeprom, 160, 95, 160, "Max Voltage Limit", "V", 0.1},
    {34, 2, A::kEeprom, 95, 95, 160, "Min Voltage Limit", "V", 0.1},
    {36, 2, A::kEeprom, 885, 0, 885, "PWM Limit", "%", 0.113},
    {38, 2, A::kEeprom, 1193, 0, 1193, "Current Limit", "mA", 2.69},
    {44, 4, A::kEeprom, 330, 0, 1023, "Velocity Limit", "rpm", 0.229},
    {48, 4, A::kEeprom, 4095, 0, 4095, "Max Position Limit", "deg", 0.088},
    {52, 4, A::kEeprom, 0, 0, 4095, "Min Position Limit", "deg", 0.088},
    {60, 1, A::kEeprom, 0, 0, 3, "Startup Configuration", "", 1},
    {63, 1, A::kEeprom, 52, 0, 255, "Shutdown", "", 1},
    {64, 1, A::kRam, 0, 0, 1, "Torque Enable", "", 1},
    {65, 1, A::kRam, 0, 0, 1, "LED", "", 1},
    {68, 1, A::kRam, 2, 0, 2, "Status Return Level", "", 1},
    {69, 1, A::kReadOnly, 0, 0, 1, "Registered Instruction", "", 1},
    {70, 1, A::kReadOnly, 0, 0, 255, "Hardware Error Status", "", 1},
    {76, 2, A::kRam, 1920, 0, 16383, "Velocity I Gain", "", 1},
    {78, 2, A::kRam, 100, 0, 16383, "Velocity P Gain", "", 1},
    {80, 2, A::kRam, 0, 0, 16383, "Position D Gain", "", 1},
    {82, 2, A::kRam, 0, 0, 16383, "Position I Gain", "", 1},
    {84, 2, A::kRam, 800, 0, 16383, "Position P Gain", "", 1},
    {88, 2, A::kRam, 0, 0, 16383, "Feedforward 2nd Gain", "", 1},
    {90, 2, A::kRam, 0, 0, 16383, "Feedforward 1st Gain", "", 1},
    {98, 1, A::kRam, 0, 0, 127, "Bus Watchdog", "ms", 20},
    {100, 2, A::kRam, 885, -885, 885, "Goal PWM", "%", 0.113},
    {102, 2, A::kRam, 1193, -1193, 1193, "Goal Current", "mA", 2.69},
    {104, 4, A::kRam, 0, -1023, 1023, "Goal Velocity", "rpm", 0.229},
    {108, 4, A::kRam, 0, 0, 32767, "Profile Acceleration", "rev/min^2", 214.577},
    {112, 4, A::kRam, 0, 0, 32767, "Profile Velocity", "rpm", 0.229},
    {116, 4, A::kRam, 2048, kI32Min, kI32Max, "Goal Position", "deg", 0.088},  // limits apart
    {120, 2, A::kReadOnly, 0, 0, 32767, "Realtime Tick", "ms", 1},
    {122, 1, A::kReadOnly, 0, 0, 1, "Moving", "", 1},
    {123, 1, A::kReadOnly, 0, 0, 255, "Moving Status", "", 1},
    {124, 2, A::kReadOnly, 0, -32768, 32767, "Present PWM", "%", 0.113},
    {126, 2, A::kReadOnly, 0, -32768, 32767, "Present Current", "mA", 2.69},
    {128, 4, A::kReadOnly, 0, kI32Min, kI32Max, "Present Velocity", "rpm", 0.229},
    {132, 4, A::kReadOnly, 2048, kI32Min, kI32Max, "Present Position", "deg", 0.088},
    {136, 4, A::kReadOnly, 0, kI32Min, kI32Max, "Velocity Trajectory", "rpm", 0.229},
    {140, 4, A::kReadOnly, 2048, kI32Min, kI32Max, "Position Trajectory", "deg", 0.088},
    {144, 2, A::kReadOnly, 120, 0, 65535, "Present Input Voltage", "V", 0.1},
    {146, 1, A::kReadOnly, 32, 0, 255, "Present Temperature", "degC", 1},
}};

}  // namespace

std::span<const Field> fields() { return kFields; }

std::optional<Field> fieldAt(std::uint16_t address) {
  for (const Field& f : kFields) {
    if (address >= f.address && address < f.address + f.size) return f;
  }
  return std::nullopt;
}

std::int64_t decode(const Field& field, std::span<const std::uint8_t> bytes) {
  std::uint64_t raw = 0;
  for (int i = field.size - 1; i >= 0; --i) raw = (raw << 8) | bytes[static_cast<std::size_t>(i)];
  if (field.minValue < 0) {  // signed field: sign-extend from its width
    const std::uint64_t sign = std::uint64_t{1} << (8 * field.size - 1);
    return static_cast<std::int64_t>(raw ^ sign) - static_cast<std::int64_t>(sign);
  }
  return static_cast<std::int64_t>(raw);
}

const char* accessName(Access access) {
  switch (access) {
    case Access::kReadOnly:
      return "read-only";
    case Access::kEeprom:
      return "EEPROM";
    case Access::kRam:
      return "RAM";
  }
  return "?";
}

}  // namespace ballcloth::device::xm430
