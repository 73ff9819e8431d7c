#include "device/dynamixel/fingertip_servos.h"

#include <algorithm>

#include "device/dynamixel/control_table.h"

namespace ballcloth::device::dxl {
namespace {

BusStatus invalid(std::string message) {
  return {BusError::kInvalidArgument, kBroadcastId, 0, std::move(message)};
}

}  // namespace

FingertipServos::FingertipServos(BusClient& bus, FingertipCalibration calibration)
    : bus_(bus), calibration_(calibration) {}

std::array<std::uint8_t, 2> FingertipServos::ids() const {
  return {calibration_.fingers[0].servoId, calibration_.fingers[1].servoId};
}

BusResult<std::array<PingReply, 2>> FingertipServos::ping() {
  BusResult<std::array<PingReply, 2>> result;
  for (std::size_t i = 0; i < 2; ++i) {
    BusResult<PingReply> one = bus_.ping(ids()[i]);
    if (!one.ok()) {
      result.status = one.status;
      return result;
    }
    result.value[i] = one.value;
  }
  return result;
}

BusStatus FingertipServos::setTorque(bool on) {
  const std::array<SyncWriteEntry, 2> entries{
      SyncWriteEntry{ids()[0], {static_cast<std::uint8_t>(on)}},
      SyncWriteEntry{ids()[1], {static_cast<std::uint8_t>(on)}}};
  return bus_.syncWrite(reg::kTorqueEnable.address, reg::kTorqueEnable.size, entries);
}

BusResult<bool> FingertipServos::torqueEnabled() {
  BusResult<bool> result;
  auto r = bus_.syncRead(reg::kTorqueEnable.address, reg::kTorqueEnable.size, ids());
  result.status = r.status;
  if (r.ok()) result.value = r.value[0].data[0] == 1 && r.value[1].data[0] == 1;
  return result;
}

BusStatus FingertipServos::setGoalTicks(const std::array<std::int32_t, 2>& ticks) {
  std::array<SyncWriteEntry, 2> entries;
  for (std::size_t i = 0; i < 2; ++i) {
    if (ticks[i] < 0 || ticks[i] > kMaxPositionTicks) {
      return invalid("finger " + std::to_string(i + 1) + " goal " + std::to_string(ticks[i]) +
                     " ticks is outside 0..4095");
    }
    entries[i].id = ids()[i];
    appendLe(entries[i].data, static_cast<std::uint32_t>(ticks[i]), reg::kGoalPosition.size);
  }
  return bus_.syncWrite(reg::kGoalPosition.address, reg::kGoalPosition.size, entries);
}

BusStatus FingertipServos::setGoalsMm(const Eigen::Vector2d& zMm) {
  if (!zMm.allFinite()) return invalid("fingertip goal is not a finite number");
  std::array<std::int32_t, 2> ticks{};
  for (std::size_t i = 0; i < 2; ++i) {
    // Range-check in double first so that a huge height cannot overflow the tick conversion.
    const FingerCalibration& f = calibration_.fingers[i];
    const double t = f.zeroTicks + zMm[static_cast<Eigen::Index>(i)] / (f.sign * f.mmPerTick);
    if (t < -0.5 || t > kMaxPositionTicks + 0.5) {
      return invalid("finger " + std::to_string(i + 1) + " height " +
                     std::to_string(zMm[static_cast<Eigen::Index>(i)]) +
                     " mm is beyond the servo's turn (0..4095 ticks)");
    }
    ticks[i] = f.toTicks(zMm[static_cast<Eigen::Index>(i)]);
  }
  return setGoalTicks(ticks);
}

BusResult<std::array<std::int32_t, 2>> FingertipServos::presentTicks() {
  BusResult<std::array<std::int32_t, 2>> result;
  auto r = bus_.syncRead(reg::kPresentPosition.address, reg::kPresentPosition.size, ids());
  result.status = r.status;
  if (!r.ok()) return result;
  for (std::size_t i = 0; i < 2; ++i) {
    // Present Position is a signed 32-bit value (multi-turn modes can go negative).
    result.value[i] = static_cast<std::int32_t>(readLe(r.value[i].data));
    if (r.value[i].status.hardwareAlert() && result.status.servoError == 0) {
      result.status.servoError = r.value[i].status.servoError;
      result.status.id = r.value[i].id;
      result.status.message = r.value[i].status.message;
    }
  }
  return result;
}

BusResult<Eigen::Vector2d> FingertipServos::presentMm() {
  BusResult<Eigen::Vector2d> result;
  auto ticks = presentTicks();
  result.status = ticks.status;
  if (ticks.ok()) {
    result.value = {calibration_.fingers[0].toMm(ticks.value[0]),
                    calibration_.fingers[1].toMm(ticks.value[1])};
  }
  return result;
}

BusResult<std::array<std::uint8_t, 2>> FingertipServos::hardwareErrors() {
  BusResult<std::array<std::uint8_t, 2>> result;
  auto r = bus_.syncRead(reg::kHardwareErrorStatus.address, reg::kHardwareErrorStatus.size, ids());
  result.status = r.status;
  if (r.ok()) result.value = {r.value[0].data[0], r.value[1].data[0]};
  return result;
}

BusStatus FingertipServos::writePositionLimits(double zMinMm, double zMaxMm) {
  if (!(zMinMm < zMaxMm)) return invalid("position limits need zMin < zMax");
  std::array<std::array<std::int32_t, 2>, 2> limits{};  // [finger] = {min, max} ticks
  for (std::size_t i = 0; i < 2; ++i) {
    const FingerCalibration& f = calibration_.fingers[i];
    const std::int32_t a = f.toTicks(zMinMm);
    const std::int32_t b = f.toTicks(zMaxMm);
    limits[i] = {std::min(a, b), std::max(a, b)};
    if (limits[i][0] < 0 || limits[i][1] > kMaxPositionTicks) {
      return invalid("finger " + std::to_string(i + 1) + ": travel " + std::to_string(zMinMm) +
                     ".." + std::to_string(zMaxMm) + " mm maps to ticks " +
                     std::to_string(limits[i][0]) + ".." + std::to_string(limits[i][1]) +
                     ", outside 0..4095; check the calibration");
    }
  }
  if (BusStatus s = setTorque(false); !s.ok()) return s;
  for (std::size_t i = 0; i < 2; ++i) {
    if (BusStatus s =
            bus_.write(ids()[i], reg::kMinPositionLimit, static_cast<std::uint32_t>(limits[i][0]));
        !s.ok()) {
      return s;
    }
    if (BusStatus s =
            bus_.write(ids()[i], reg::kMaxPositionLimit, static_cast<std::uint32_t>(limits[i][1]));
        !s.ok()) {
      return s;
    }
  }
  return {};
}

BusStatus FingertipServos::reboot() {
  for (std::uint8_t id : ids()) {
    if (BusStatus s = bus_.reboot(id); !s.ok()) return s;
  }
  return {};
}

}  // namespace ballcloth::device::dxl
