// One emulated Dynamixel XM430-W210 (model 1030) in position mode: its control table
// (device/dynamixel/xm430_control_table.h) and how it answers PING, READ, WRITE and REBOOT, per
// ROBOTIS' Protocol 2.0 and X-series e-Manual:
//   - the EEPROM area (addresses below 64) is writable only with torque off, else Access error;
//   - read-only and undefined addresses refuse writes with Access error; a write that covers part
//     of a field is a Data Length error; a value outside a field's range is a Data Range error;
//   - a Goal Position outside [Min Position Limit, Max Position Limit] is a Data Limit error;
//   - turning torque on makes the servo hold where it is (Goal Position := Present Position);
//   - with torque on, Present Position follows Goal Position with the trapezoidal position profile
//     of Profile Velocity / Profile Acceleration (ServoMotion); Profile Velocity 0 means "as fast as
//     the Velocity Limit allows";
//   - a hardware error (injected by tests) turns torque off, sets bit 7 of every status error byte
//     and refuses torque on until a REBOOT, which also resets the RAM area to its defaults;
//   - Bus Watchdog (98, 20 ms units, 1..127): with torque on, a servo that receives no instruction
//     packet for longer than that stops where it is and the register reads -1 (0xFF); from then on
//     a Goal Position write is a Data Range error, until the host writes 0 to the register. The
//     bus (DynamixelBusSim) reports every well-formed packet on the line through
//     noteInstruction(): a servo hears the whole bus;
//   - REG WRITE checks the write as WRITE would and holds it (Registered Instruction reads 1) until
//     ACTION carries it out; a REBOOT or FACTORY RESET forgets it;
//   - FACTORY RESET restores every field's default: 0xFF all of them (ID 1, 57600 baud), 0x01 all
//     but the ID, 0x02 all but the ID and the baud; any other option is a Data Range error. The
//     servo restarts, so torque is off; its status goes out before the reset, from the old ID;
//   - the servo listens at the bit rate of its Baud Rate register (listenBaud()); a new baud takes
//     effect after the status of the write that set it, as that status is built first.
// Instruction framing, broadcast and SYNC handling live in DynamixelBusSim; this class sees one
// decoded instruction at a time. Not thread-safe: the bus serialises access.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "device/dynamixel/status_error.h"
#include "device/dynamixel/xm430_control_table.h"
#include "device/simulation/servo_motion.h"

namespace ballcloth::device {

// What a servo answers to one instruction: the status packet's error byte and parameters.
struct ServoStatus {
  std::uint8_t error = 0;  // StatusErrorCode in bits 0..6, dxl::kHardwareAlertBit
  std::vector<std::uint8_t> params;
};

class DynamixelServoSim {
 public:
  // A factory-fresh servo with the given ID, its output shaft at initialPositionTicks.
  explicit DynamixelServoSim(std::uint8_t id, std::int32_t initialPositionTicks = 2048);

  std::uint8_t id() const;
  // Status Return Level: 0 answers PING only, 1 PING and READ, 2 everything.
  std::uint8_t statusReturnLevel() const;

  ServoStatus ping() const;  // params: model number (2 bytes), firmware version
  ServoStatus read(std::uint16_t address, std::uint16_t length) const;
  ServoStatus write(std::uint16_t address, std::span<const std::uint8_t> data);
  ServoStatus reboot();
  ServoStatus registerWrite(std::uint16_t address, std::span<const std::uint8_t> data);
  ServoStatus action();
  static constexpr std::uint8_t kResetAll = 0xFF;
  static constexpr std::uint8_t kResetAllButId = 0x01;
  static constexpr std::uint8_t kResetAllButIdAndBaud = 0x02;
  ServoStatus factoryReset(std::uint8_t option);

  // The bit rate the servo listens and answers at (its Baud Rate register).
  int listenBaud() const;
  // Sets the Baud Rate register as a previous project left it; throws std::invalid_argument for a
  // rate the X series does not have.
  void setBaud(int baud);
  // Return Delay Time: how long after an instruction's last byte the status starts.
  double returnDelayS() const;
  // The status for an instruction the servo does not implement, or a malformed one.
  ServoStatus refuse(dxl::StatusErrorCode error) const;

  // Advances the motion by dtS seconds and refreshes the Present / Moving fields; runs the bus
  // watchdog.
  void advance(double dtS);
  // An instruction packet arrived: the bus watchdog starts over.
  void noteInstruction() { silentS_ = 0.0; }
  // The bus watchdog fired (Bus Watchdog reads -1) and has not been cleared.
  bool busWatchdogFired() const;

  bool torqueOn() const;
  std::int32_t presentPositionTicks() const;
  // The bench behind the servo (docs/model.md, "The simulated bench"): lag between the profile and
  // the horn, backlash (in ticks) between the horn and the fingertip. None by default.
  void setDrive(const ServoDrive& drive) { motion_.setDrive(drive); }
  // Where the fingertip's drive is, in ticks: Present Position behind the backlash.
  double fingertipTicks() const { return motion_.output(); }
  std::int32_t goalPositionTicks() const;
  // Sets Hardware Error Status bits (e.g. 0x04 overheating, 0x20 overload): torque goes off.
  void injectHardwareError(std::uint8_t bits);

 private:
  std::int64_t get(std::uint16_t address) const;  // a whole field, sign-extended
  void set(std::uint16_t address, std::int64_t value);
  std::uint8_t alert() const;
  dxl::StatusErrorCode checkWrite(std::uint16_t address, std::span<const std::uint8_t> data) const;
  void applyProfile();
  void resetRam();

  std::array<std::uint8_t, xm430::kTableSize> table_{};
  ServoMotion motion_;
  double tickClockS_ = 0.0;
  double silentS_ = 0.0;  // with torque on, since the last instruction packet
  std::uint16_t registeredAddress_ = 0;  // the REG WRITE waiting for ACTION
  std::vector<std::uint8_t> registeredData_;
};

}  // namespace ballcloth::device
