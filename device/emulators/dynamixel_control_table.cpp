#include "device/emulators/dynamixel_control_table.h"

#include <array>

namespace ballcloth::device::xm430 {
namespace {

using A = Access;
constexpr std::int64_t kI32Min = -2147483648LL;
constexpr std::int64_t kI32Max = 2147483647LL;

// Ranges are the e-Manual's; read-only fields carry their full type range.
constexpr std::array<Field, 52> kFields{{
    {0, 2, A::kReadOnly, dxl::kXm430W210ModelNumber, 0, 65535},
    {2, 4, A::kReadOnly, 0, kI32Min, kI32Max},  // Model Information
    {6, 1, A::kReadOnly, kFirmwareVersion, 0, 255},
    {7, 1, A::kEeprom, 1, 0, 252},               // ID
    {8, 1, A::kEeprom, 1, 0, 7},                 // Baud Rate (1 = 57600)
    {9, 1, A::kEeprom, 250, 0, 254},             // Return Delay Time, 2 us units
    {10, 1, A::kEeprom, 0, 0, 13},               // Drive Mode
    {11, 1, A::kEeprom, 3, 0, 16},               // Operating Mode (3 = position)
    {12, 1, A::kEeprom, 255, 0, 255},            // Secondary ID
    {13, 1, A::kEeprom, 2, 1, 2},                // Protocol Type
    {20, 4, A::kEeprom, 0, -1044479, 1044479},   // Homing Offset
    {24, 4, A::kEeprom, 10, 0, 1023},            // Moving Threshold, 0.229 rpm
    {31, 1, A::kEeprom, 80, 0, 100},             // Temperature Limit, deg C
    {32, 2, A::kEeprom, 160, 95, 160},           // Max Voltage Limit, 0.1 V
    {34, 2, A::kEeprom, 95, 95, 160},            // Min Voltage Limit
    {36, 2, A::kEeprom, 885, 0, 885},            // PWM Limit
    {38, 2, A::kEeprom, 1193, 0, 1193},          // Current Limit
    {44, 4, A::kEeprom, 330, 0, 1023},           // Velocity Limit
    {48, 4, A::kEeprom, 4095, 0, 4095},          // Max Position Limit
    {52, 4, A::kEeprom, 0, 0, 4095},             // Min Position Limit
    {60, 1, A::kEeprom, 0, 0, 3},                // Startup Configuration
    {63, 1, A::kEeprom, 52, 0, 255},             // Shutdown
    {64, 1, A::kRam, 0, 0, 1},                   // Torque Enable
    {65, 1, A::kRam, 0, 0, 1},                   // LED
    {68, 1, A::kRam, 2, 0, 2},                   // Status Return Level
    {69, 1, A::kReadOnly, 0, 0, 1},              // Registered Instruction
    {70, 1, A::kReadOnly, 0, 0, 255},            // Hardware Error Status
    {76, 2, A::kRam, 1920, 0, 16383},            // Velocity I Gain
    {78, 2, A::kRam, 100, 0, 16383},             // Velocity P Gain
    {80, 2, A::kRam, 0, 0, 16383},               // Position D Gain
    {82, 2, A::kRam, 0, 0, 16383},               // Position I Gain
    {84, 2, A::kRam, 800, 0, 16383},             // Position P Gain
    {88, 2, A::kRam, 0, 0, 16383},               // Feedforward 2nd Gain
    {90, 2, A::kRam, 0, 0, 16383},               // Feedforward 1st Gain
    {98, 1, A::kRam, 0, 0, 127},                 // Bus Watchdog
    {100, 2, A::kRam, 885, -885, 885},           // Goal PWM
    {102, 2, A::kRam, 1193, -1193, 1193},        // Goal Current
    {104, 4, A::kRam, 0, -1023, 1023},           // Goal Velocity
    {108, 4, A::kRam, 0, 0, 32767},              // Profile Acceleration, 214.577 rev/min^2
    {112, 4, A::kRam, 0, 0, 32767},              // Profile Velocity, 0.229 rpm
    {116, 4, A::kRam, 2048, kI32Min, kI32Max},   // Goal Position (limits checked separately)
    {120, 2, A::kReadOnly, 0, 0, 32767},         // Realtime Tick, ms
    {122, 1, A::kReadOnly, 0, 0, 1},             // Moving
    {123, 1, A::kReadOnly, 0, 0, 255},           // Moving Status
    {124, 2, A::kReadOnly, 0, -32768, 32767},    // Present PWM
    {126, 2, A::kReadOnly, 0, -32768, 32767},    // Present Current
    {128, 4, A::kReadOnly, 0, kI32Min, kI32Max}, // Present Velocity
    {132, 4, A::kReadOnly, 2048, kI32Min, kI32Max},  // Present Position
    {136, 4, A::kReadOnly, 0, kI32Min, kI32Max},     // Velocity Trajectory
    {140, 4, A::kReadOnly, 2048, kI32Min, kI32Max},  // Position Trajectory
    {144, 2, A::kReadOnly, 120, 0, 65535},           // Present Input Voltage, 0.1 V
    {146, 1, A::kReadOnly, 32, 0, 255},              // Present Temperature, deg C
}};

}  // namespace

std::span<const Field> fields() { return kFields; }

std::optional<Field> fieldAt(std::uint16_t address) {
  for (const Field& f : kFields) {
    if (address >= f.address && address < f.address + f.size) return f;
  }
  return std::nullopt;
}

}  // namespace ballcloth::device::xm430
