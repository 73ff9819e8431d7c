#include "device/dynamixel/servo_setup.h"

#include <thread>

namespace ballcloth::device::dxl {
namespace {

SetupResult fail(SetupError error, std::string message) { return {error, std::move(message), {}}; }

SetupResult busFailure(const BusStatus& status) { return fail(SetupError::kBus, status.message); }

std::string servoName(std::uint8_t id) { return "servo " + std::to_string(id); }

}  // namespace

BusResult<std::vector<TableRow>> ServoSetup::readTable(std::uint8_t id) {
  BusResult<std::vector<TableRow>> result;
  const BusResult<Bytes> raw = bus_.read(id, 0, xm430::kTableSize);
  result.status = raw.status;
  if (!raw.ok()) return result;
  for (const xm430::Field& f : xm430::fields()) {
    TableRow row{f, xm430::decode(f, std::span(raw.value).subspan(f.address, f.size)), 0.0};
    row.value = static_cast<double>(row.raw) * f.scale;
    result.value.push_back(row);
  }
  return result;
}

SetupResult ServoSetup::checkTorqueOff(std::uint8_t id) {
  const BusResult<std::uint32_t> torque = bus_.read(id, reg::kTorqueEnable);
  if (!torque.ok()) return busFailure(torque.status);
  if (torque.value != 0) {
    return fail(SetupError::kTorqueOn,
                servoName(id) +
                    " has torque on: EEPROM settings (ID, baud, position limits) can only be "
                    "written with torque off");
  }
  return {};
}

SetupResult ServoSetup::setTorque(std::uint8_t id, bool on) {
  const BusStatus written = bus_.write(id, reg::kTorqueEnable, on ? 1 : 0);
  if (!written.ok()) return busFailure(written);
  const BusResult<std::uint32_t> back = bus_.read(id, reg::kTorqueEnable);
  if (!back.ok()) return busFailure(back.status);
  if ((back.value != 0) != on) {
    return fail(SetupError::kNotVerified,
                servoName(id) + " reads Torque Enable " + std::to_string(back.value));
  }
  return {SetupError::kNone, {}, servoName(id) + " reads torque " + (on ? "on" : "off")};
}

SetupResult ServoSetup::setId(std::uint8_t id, std::uint8_t newId) {
  if (newId > kMaxId) {
    return fail(SetupError::kInvalidArgument,
                "new ID " + std::to_string(newId) + " is not a servo ID (0..252)");
  }
  if (newId == id) {
    return fail(SetupError::kInvalidArgument, servoName(id) + " already has ID " + std::to_string(id));
  }
  if (SetupResult torque = checkTorqueOff(id); !torque.ok()) return torque;
  if (bus_.ping(newId).ok()) {
    return fail(SetupError::kIdTaken, "another servo already answers at ID " +
                                          std::to_string(newId) + ": choose a free ID");
  }
  // The status of this write may come from either ID depending on the firmware; the PINGs after it
  // decide.
  const BusStatus written = bus_.write(id, reg::kId, newId);
  if (written.error == BusError::kServoError) return busFailure(written);
  const BusResult<PingReply> atNew = bus_.ping(newId);
  if (!atNew.ok()) {
    return fail(SetupError::kNotVerified, "no answer at the new ID " + std::to_string(newId) +
                                              " after the change: " + atNew.status.message);
  }
  if (bus_.ping(id).ok()) {
    return fail(SetupError::kNotVerified,
                "a servo still answers at ID " + std::to_string(id) +
                    " after the change: two servos may have shared it");
  }
  return {SetupError::kNone, {}, "servo answers at ID " + std::to_string(newId) + ", none at " +
                                     std::to_string(id)};
}

SetupResult ServoSetup::setBaud(std::uint8_t id, int baud) {
  const int code = codeFromBaud(baud);
  if (code < 0) {
    return fail(SetupError::kInvalidArgument,
                std::to_string(baud) +
                    " is not a Dynamixel X-series baud (9600, 57600, 115200, 1000000, 2000000, "
                    "3000000, 4000000, 4500000)");
  }
  Transport& port = bus_.transport();
  const int oldBaud = port.baud();
  if (baud == oldBaud) {
    return fail(SetupError::kInvalidArgument,
                servoName(id) + " already answers at " + std::to_string(baud) + " baud");
  }
  if (SetupResult torque = checkTorqueOff(id); !torque.ok()) return torque;
  // The status leaves at the old rate; the servo listens at the new one after it.
  const BusStatus written = bus_.write(id, reg::kBaudRate, static_cast<std::uint32_t>(code));
  if (!written.ok()) return busFailure(written);
  if (const TransportStatus set = port.setBaud(baud); !set.ok()) {
    return fail(SetupError::kNotVerified,
                servoName(id) + " was set to " + std::to_string(baud) +
                    " baud, but the port cannot follow: " + set.message);
  }
  const BusResult<PingReply> pinged = bus_.ping(id);
  if (!pinged.ok()) {
    port.setBaud(oldBaud);
    return fail(SetupError::kNotVerified, "no answer from " + servoName(id) + " at " +
                                              std::to_string(baud) +
                                              " baud after the change: scan to find it");
  }
  return {SetupError::kNone, {}, servoName(id) + " answers at " + std::to_string(baud) + " baud"};
}

SetupResult ServoSetup::setLimits(std::uint8_t id, std::int32_t minTicks, std::int32_t maxTicks) {
  if (minTicks < 0 || maxTicks > kMaxPositionTicks || minTicks > maxTicks) {
    return fail(SetupError::kInvalidArgument,
                "position limits must satisfy 0 <= MIN <= MAX <= 4095 ticks, got MIN " +
                    std::to_string(minTicks) + " MAX " + std::to_string(maxTicks));
  }
  if (SetupResult torque = checkTorqueOff(id); !torque.ok()) return torque;
  if (BusStatus s = bus_.write(id, reg::kMinPositionLimit, static_cast<std::uint32_t>(minTicks));
      !s.ok()) {
    return busFailure(s);
  }
  if (BusStatus s = bus_.write(id, reg::kMaxPositionLimit, static_cast<std::uint32_t>(maxTicks));
      !s.ok()) {
    return busFailure(s);
  }
  const BusResult<std::uint32_t> minBack = bus_.read(id, reg::kMinPositionLimit);
  const BusResult<std::uint32_t> maxBack = bus_.read(id, reg::kMaxPositionLimit);
  if (!minBack.ok()) return busFailure(minBack.status);
  if (!maxBack.ok()) return busFailure(maxBack.status);
  const std::string readBack = "reads back MIN " + std::to_string(minBack.value) + " MAX " +
                               std::to_string(maxBack.value);
  if (static_cast<std::int32_t>(minBack.value) != minTicks ||
      static_cast<std::int32_t>(maxBack.value) != maxTicks) {
    return fail(SetupError::kNotVerified, servoName(id) + " " + readBack);
  }
  return {SetupError::kNone, {}, servoName(id) + " " + readBack + " ticks"};
}

SetupResult ServoSetup::reboot(std::uint8_t id) {
  const BusStatus sent = bus_.reboot(id);
  if (!sent.ok()) return busFailure(sent);
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::seconds(1);
  while (Clock::now() < deadline) {
    if (bus_.ping(id).ok()) return {SetupError::kNone, {}, servoName(id) + " is back after the reboot"};
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return fail(SetupError::kNotVerified, servoName(id) + " did not answer within 1 s of the reboot");
}

}  // namespace ballcloth::device::dxl
