// The control table of a Dynamixel XM430-W210 (model 1030): where each field sits, how wide it is,
// whether it is EEPROM (writable only with torque off), RAM or read-only, its factory default, its
// valid range, and its name and unit as a person reads them. Addresses, defaults and units follow
// ROBOTIS' X-series e-Manual (XM430-W210 page); docs/hardware.md section 4 lists the ones ballcloth
// uses. The servo emulator (device/emulators) holds its registers by this table, and
// `ballcloth-cli servo table` reads a servo out by it.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "device/dynamixel/control_table.h"

namespace ballcloth::device::xm430 {

inline constexpr std::uint8_t kFirmwareVersion = 38;  // what the emulated servo reports

enum class Access { kReadOnly, kEeprom, kRam };

struct Field {
  std::uint16_t address;
  std::uint8_t size;  // bytes, little-endian
  Access access;
  std::int64_t defaultValue;
  std::int64_t minValue;  // < 0: a signed field
  std::int64_t maxValue;
  const char* name;  // as the e-Manual names it
  const char* unit;  // unit of one raw step after scale, "" for a plain number or a code
  double scale;      // value in unit = raw * scale
};

// Addresses beyond the driver's registers (device/dynamixel/control_table.h).
inline constexpr std::uint16_t kAddrMovingThreshold = 24;
inline constexpr std::uint16_t kAddrVelocityLimit = 44;
inline constexpr std::uint16_t kAddrBusWatchdog = 98;  // 20 ms units; 0 off; reads -1 once fired
inline constexpr std::uint16_t kAddrRealtimeTick = 120;
inline constexpr std::uint16_t kAddrMovingStatus = 123;
inline constexpr std::uint16_t kAddrPresentVelocity = 128;
inline constexpr std::uint16_t kAddrVelocityTrajectory = 136;
inline constexpr std::uint16_t kAddrPositionTrajectory = 140;
inline constexpr std::uint16_t kAddrPresentInputVoltage = 144;
inline constexpr std::uint16_t kAddrRegisteredInstruction = 69;
inline constexpr std::uint16_t kTableSize = 147;  // one past Present Temperature

// Every defined field, ordered by address.
std::span<const Field> fields();
// The field that holds address, if any (gaps between fields are reserved).
std::optional<Field> fieldAt(std::uint16_t address);

// The field's value from its raw little-endian bytes (sign-extended for a signed field).
std::int64_t decode(const Field& field, std::span<const std::uint8_t> bytes);

// "EEPROM", "RAM" or "read-only".
const char* accessName(Access access);

}  // namespace ballcloth::device::xm430
