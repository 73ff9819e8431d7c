#include "device/emulators/dynamixel_servo_sim.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ballcloth::device {
namespace {

using dxl::StatusErrorCode;
using xm430::Access;
using xm430::Field;

constexpr double kTicksPerRev = 4096.0;
constexpr double kVelocityUnitRpm = 0.229;

bool covers(std::uint16_t address, std::size_t length, std::uint16_t fieldAddress) {
  return fieldAddress >= address && fieldAddress < address + length;
}

}  // namespace

DynamixelServoSim::DynamixelServoSim(std::uint8_t id, std::int32_t initialPositionTicks)
    : motion_(ServoProfile{}, initialPositionTicks) {
  for (const Field& f : xm430::fields()) set(f.address, f.defaultValue);
  set(dxl::reg::kId.address, id);
  set(dxl::reg::kPresentPosition.address, initialPositionTicks);
  set(dxl::reg::kGoalPosition.address, initialPositionTicks);
  set(xm430::kAddrPositionTrajectory, initialPositionTicks);
  applyProfile();
}

std::uint8_t DynamixelServoSim::id() const { return table_[dxl::reg::kId.address]; }

std::uint8_t DynamixelServoSim::statusReturnLevel() const {
  return table_[dxl::reg::kStatusReturnLevel.address];
}

bool DynamixelServoSim::torqueOn() const { return table_[dxl::reg::kTorqueEnable.address] != 0; }

std::int32_t DynamixelServoSim::presentPositionTicks() const {
  return static_cast<std::int32_t>(get(dxl::reg::kPresentPosition.address));
}

std::int32_t DynamixelServoSim::goalPositionTicks() const {
  return static_cast<std::int32_t>(get(dxl::reg::kGoalPosition.address));
}

std::int64_t DynamixelServoSim::get(std::uint16_t address) const {
  const Field f = *xm430::fieldAt(address);
  return xm430::decode(f, std::span<const std::uint8_t>(table_).subspan(f.address, f.size));
}

void DynamixelServoSim::set(std::uint16_t address, std::int64_t value) {
  const Field f = *xm430::fieldAt(address);
  const auto raw = static_cast<std::uint64_t>(value);
  for (int i = 0; i < f.size; ++i) table_[f.address + i] = static_cast<std::uint8_t>(raw >> (8 * i));
}

std::uint8_t DynamixelServoSim::alert() const {
  return table_[dxl::reg::kHardwareErrorStatus.address] != 0 ? dxl::kHardwareAlertBit : 0;
}

ServoStatus DynamixelServoSim::refuse(StatusErrorCode error) const {
  return ServoStatus{static_cast<std::uint8_t>(static_cast<std::uint8_t>(error) | alert()), {}};
}

ServoStatus DynamixelServoSim::ping() const {
  return ServoStatus{alert(),
                     {static_cast<std::uint8_t>(dxl::kXm430W210ModelNumber & 0xFF),
                      static_cast<std::uint8_t>(dxl::kXm430W210ModelNumber >> 8), xm430::kFirmwareVersion}};
}

ServoStatus DynamixelServoSim::read(std::uint16_t address, std::uint16_t length) const {
  if (length == 0) return refuse(StatusErrorCode::kDataLength);
  if (address + length > xm430::kTableSize) return refuse(StatusErrorCode::kAccess);
  ServoStatus s{alert(), {}};
  s.params.assign(table_.begin() + address, table_.begin() + address + length);
  return s;
}

StatusErrorCode DynamixelServoSim::checkWrite(std::uint16_t address,
                                           std::span<const std::uint8_t> data) const {
  if (data.empty()) return StatusErrorCode::kDataLength;
  if (address + data.size() > xm430::kTableSize) return StatusErrorCode::kAccess;
  for (std::size_t offset = 0; offset < data.size();) {
    const auto at = static_cast<std::uint16_t>(address + offset);
    const auto f = xm430::fieldAt(at);
    if (!f) return StatusErrorCode::kAccess;  // reserved address
    if (f->address < address || f->address + f->size > address + data.size()) {
      return StatusErrorCode::kDataLength;  // the write cuts the field
    }
    if (f->access == Access::kReadOnly) return StatusErrorCode::kAccess;
    if (f->access == Access::kEeprom && torqueOn()) return StatusErrorCode::kAccess;
    const std::int64_t value = xm430::decode(*f, data.subspan(offset, f->size));
    if (value < f->minValue || value > f->maxValue) return StatusErrorCode::kDataRange;
    if (f->address == dxl::reg::kGoalPosition.address && busWatchdogFired()) {
      return StatusErrorCode::kDataRange;  // goals are read-only after a bus watchdog error
    }
    if (f->address == dxl::reg::kGoalPosition.address &&
        (value < get(dxl::reg::kMinPositionLimit.address) || value > get(dxl::reg::kMaxPositionLimit.address))) {
      return StatusErrorCode::kDataLimit;
    }
    if (f->address == dxl::reg::kTorqueEnable.address && value == 1 && alert() != 0) {
      return StatusErrorCode::kResultFail;  // shut down by a hardware error until REBOOT
    }
    offset += f->size;
  }
  return StatusErrorCode::kNone;
}

ServoStatus DynamixelServoSim::write(std::uint16_t address, std::span<const std::uint8_t> data) {
  if (const auto error = checkWrite(address, data); error != StatusErrorCode::kNone) {
    return refuse(error);
  }
  const bool wasOn = torqueOn();
  std::copy(data.begin(), data.end(), table_.begin() + address);
  const bool goalWritten = covers(address, data.size(), dxl::reg::kGoalPosition.address);
  if (torqueOn() && !wasOn) {
    // The servo holds where it is when torque comes on, unless this very write set a goal.
    if (!goalWritten) set(dxl::reg::kGoalPosition.address, presentPositionTicks());
    motion_.reset(presentPositionTicks());
  } else if (!torqueOn() && wasOn) {
    motion_.hold();
  }
  if (covers(address, data.size(), dxl::reg::kProfileAcceleration.address) ||
      covers(address, data.size(), dxl::reg::kProfileVelocity.address) ||
      covers(address, data.size(), xm430::kAddrVelocityLimit)) {
    applyProfile();
  }
  if (torqueOn()) motion_.setGoal(static_cast<double>(goalPositionTicks()));
  return ServoStatus{alert(), {}};
}

ServoStatus DynamixelServoSim::reboot() {
  // The status goes out before the servo restarts, so it still carries the alert.
  ServoStatus s{alert(), {}};
  table_[dxl::reg::kHardwareErrorStatus.address] = 0;
  registeredData_.clear();
  resetRam();
  return s;
}

ServoStatus DynamixelServoSim::registerWrite(std::uint16_t address,
                                             std::span<const std::uint8_t> data) {
  // The write is checked now, so a REG WRITE the servo could never carry out is refused at once.
  if (const auto error = checkWrite(address, data); error != StatusErrorCode::kNone) {
    return refuse(error);
  }
  registeredAddress_ = address;
  registeredData_.assign(data.begin(), data.end());
  table_[xm430::kAddrRegisteredInstruction] = 1;
  return ServoStatus{alert(), {}};
}

ServoStatus DynamixelServoSim::action() {
  if (table_[xm430::kAddrRegisteredInstruction] == 0) return ServoStatus{alert(), {}};
  table_[xm430::kAddrRegisteredInstruction] = 0;
  const std::vector<std::uint8_t> data = std::move(registeredData_);
  registeredData_.clear();
  return write(registeredAddress_, data);
}

ServoStatus DynamixelServoSim::factoryReset(std::uint8_t option) {
  if (option != kResetAll && option != kResetAllButId && option != kResetAllButIdAndBaud) {
    return refuse(StatusErrorCode::kDataRange);
  }
  // The status goes out before the reset, from the servo as it was.
  ServoStatus s{alert(), {}};
  const std::uint8_t id = table_[dxl::reg::kId.address];
  const std::uint8_t baud = table_[dxl::reg::kBaudRate.address];
  const std::int32_t present = presentPositionTicks();
  for (const Field& f : xm430::fields()) set(f.address, f.defaultValue);
  if (option != kResetAll) table_[dxl::reg::kId.address] = id;
  if (option == kResetAllButIdAndBaud) table_[dxl::reg::kBaudRate.address] = baud;
  registeredData_.clear();
  set(dxl::reg::kPresentPosition.address, present);
  set(xm430::kAddrPositionTrajectory, present);
  set(dxl::reg::kGoalPosition.address, present);
  motion_.reset(present);
  applyProfile();
  return s;
}

int DynamixelServoSim::listenBaud() const {
  return dxl::baudFromCode(table_[dxl::reg::kBaudRate.address]);
}

double DynamixelServoSim::returnDelayS() const {
  return 2e-6 * table_[dxl::reg::kReturnDelayTime.address];
}

void DynamixelServoSim::setBaud(int baud) {
  const int code = dxl::codeFromBaud(baud);
  if (code < 0) throw std::invalid_argument("no Dynamixel X-series baud " + std::to_string(baud));
  table_[dxl::reg::kBaudRate.address] = static_cast<std::uint8_t>(code);
}

void DynamixelServoSim::resetRam() {
  const std::int32_t present = presentPositionTicks();
  for (const Field& f : xm430::fields()) {
    if (f.access == Access::kRam) set(f.address, f.defaultValue);
  }
  set(dxl::reg::kGoalPosition.address, present);
  motion_.reset(present);
  applyProfile();
}

void DynamixelServoSim::applyProfile() {
  std::int64_t velocity = get(dxl::reg::kProfileVelocity.address);
  const std::int64_t limit = get(xm430::kAddrVelocityLimit);
  if (velocity == 0 || velocity > limit) velocity = limit;
  motion_.setProfile(profileFromDynamixel(static_cast<std::uint32_t>(velocity),
                                          static_cast<std::uint32_t>(get(dxl::reg::kProfileAcceleration.address)),
                                          kTicksPerRev));
}

void DynamixelServoSim::injectHardwareError(std::uint8_t bits) {
  table_[dxl::reg::kHardwareErrorStatus.address] |= bits;
  if (bits != 0 && torqueOn()) {
    table_[dxl::reg::kTorqueEnable.address] = 0;
    motion_.hold();
  }
}

bool DynamixelServoSim::busWatchdogFired() const {
  return table_[xm430::kAddrBusWatchdog] == 0xFF;
}

void DynamixelServoSim::advance(double dtS) {
  if (!(dtS > 0.0)) return;
  const std::uint8_t watchdog = table_[xm430::kAddrBusWatchdog];
  silentS_ = torqueOn() ? silentS_ + dtS : 0.0;
  if (torqueOn() && watchdog >= 1 && watchdog <= 127 && silentS_ > 0.02 * watchdog) {
    table_[xm430::kAddrBusWatchdog] = 0xFF;  // -1: Bus Watchdog Error
    motion_.hold();
    set(dxl::reg::kGoalPosition.address, static_cast<std::int32_t>(std::lround(motion_.position())));
  }
  if (torqueOn()) motion_.step(dtS);
  tickClockS_ = std::fmod(tickClockS_ + dtS, 32.768);
  set(xm430::kAddrRealtimeTick, static_cast<std::int64_t>(tickClockS_ * 1000.0) % 32768);
  const auto present = static_cast<std::int32_t>(std::lround(motion_.position()));
  set(dxl::reg::kPresentPosition.address, present);
  set(xm430::kAddrPositionTrajectory, present);
  const double rpm = motion_.velocity() / kTicksPerRev * 60.0;
  const auto velocity = static_cast<std::int32_t>(std::lround(rpm / kVelocityUnitRpm));
  set(xm430::kAddrPresentVelocity, velocity);
  set(xm430::kAddrVelocityTrajectory, velocity);
  table_[dxl::reg::kMoving.address] = (torqueOn() && motion_.moving()) ? 1 : 0;
}

}  // namespace ballcloth::device
