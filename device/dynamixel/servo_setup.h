// Setting up one servo on a bench: reading its control table out with names and units, and giving
// it the ID, baud and position limits ballcloth expects, each change checked by asking the servo
// again (docs/hardware.md 3.9). EEPROM settings are written only with torque off: with torque on
// the request is refused before anything is sent (kTorqueOn), as the servo itself would refuse it.
// Blocks on the bus (up to about a second for a reboot); not thread-safe, like BusClient.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "device/dynamixel/bus_client.h"
#include "device/dynamixel/xm430_control_table.h"

namespace ballcloth::device::dxl {

enum class SetupError {
  kNone,
  kBus,              // the servo did not answer or answered with an error
  kTorqueOn,         // an EEPROM write asked for while torque is on
  kInvalidArgument,  // an ID, baud or limit out of range
  kIdTaken,          // another servo already answers at the new ID
  kNotVerified,      // the write went out but the servo does not answer as it should afterwards
};

struct SetupResult {
  SetupError error = SetupError::kNone;
  std::string message;   // English, for the CLI and logs; empty when ok
  std::string verified;  // what the check afterwards found, e.g. "servo answers at ID 3"
  bool ok() const { return error == SetupError::kNone; }
};

struct TableRow {
  xm430::Field field;
  std::int64_t raw = 0;
  double value = 0.0;  // raw * field.scale, in field.unit
};

class ServoSetup {
 public:
  explicit ServoSetup(BusClient& bus) : bus_(bus) {}

  // Every field of the control table in one READ, in address order.
  BusResult<std::vector<TableRow>> readTable(std::uint8_t id);
  SetupResult setTorque(std::uint8_t id, bool on);
  // newId 0..252, not taken; checked by a PING at the new ID and none at the old one.
  SetupResult setId(std::uint8_t id, std::uint8_t newId);
  // baud one of the X series' rates; the port follows the servo to the new rate, where the change
  // is checked by a PING. When that PING fails the port goes back to the old rate.
  SetupResult setBaud(std::uint8_t id, int baud);
  // 0 <= minTicks <= maxTicks <= 4095, read back after the write.
  SetupResult setLimits(std::uint8_t id, std::int32_t minTicks, std::int32_t maxTicks);
  // REBOOT, then PINGs until the servo is back (up to 1 s).
  SetupResult reboot(std::uint8_t id);

 private:
  // kTorqueOn when the servo's torque is on, kBus when it cannot be asked, else ok.
  SetupResult checkTorqueOff(std::uint8_t id);

  BusClient& bus_;
};

}  // namespace ballcloth::device::dxl
