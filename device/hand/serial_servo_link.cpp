#include "device/hand/serial_servo_link.h"

#include <array>
#include <chrono>
#include <cmath>

#include "device/hand/serial_hand.h"

namespace ballcloth::device {
namespace {
// Per-attempt reply timeout and retries on the servo bus. A servo answers within a millisecond,
// but a pseudo-terminal or a USB serial adapter hands the bytes over through the kernel's tty work
// queue, which heavy disk writeback can hold up for tens of milliseconds: the attempts wait that
// out rather than give up on a late reply. Two attempts stay under the 200 ms a torque request
// waits for the servo thread (serial_hand.cpp).
constexpr dxl::BusOptions kBusOptions{std::chrono::milliseconds(60), 1};
// XM430 control table: Bus Watchdog, 1 byte, 20 ms units (docs/hardware.md).
constexpr dxl::Register kBusWatchdog{98, 1};
constexpr double kBusWatchdogUnitS = 0.02;
constexpr std::uint8_t kBusWatchdogFired = 0xFF;  // -1
}  // namespace

SerialServoLink::SerialServoLink(const SerialHandOptions& options) : options_(options) {}

SerialServoLink::~SerialServoLink() = default;

ConnectFailure SerialServoLink::open() {
  close();
  const std::string& port = options_.ports.servoPort;
  auto transport = options_.transportFactory(port);
  const TransportStatus opened = transport->open(options_.ports.servoBaud);
  if (!opened.ok()) return portOpenFailure(HandLink::kServoBus, port, opened);
  bus_ = std::make_unique<dxl::BusClient>(std::move(transport), kBusOptions, options_.clock);
  servos_ = std::make_unique<dxl::FingertipServos>(*bus_, options_.calibration);
  const auto ping = servos_->ping();
  if (!ping.ok()) {
    close();
    return connectFailure(ConnectFailureCode::kServosSilent, port,
                          portMessage(HandLink::kServoBus, port,
                                      "the fingertip servos do not answer (" + ping.status.message +
                                          "); check the IDs, the baud rate and the bus power"));
  }
  const double travel = options_.safety.travelMm;
  if (const auto limits = servos_->writePositionLimits(-travel, travel); !limits.ok()) {
    close();
    return connectFailure(
        ConnectFailureCode::kServoSetup, port,
        portMessage(HandLink::kServoBus, port,
                    "cannot program the servo position limits: " + limits.message));
  }
  if (const auto armed = armBusWatchdog(); !armed.ok()) {
    close();
    return connectFailure(ConnectFailureCode::kServoSetup, port,
                          portMessage(HandLink::kServoBus, port,
                                      "cannot arm the servos' bus watchdog: " + armed.message));
  }
  return {};
}

int SerialServoLink::busWatchdogUnits() const {
  return static_cast<int>(std::lround(options_.busWatchdogS / kBusWatchdogUnitS));
}

dxl::BusResult<bool> SerialServoLink::busWatchdogFired() {
  const std::array<std::uint8_t, 2> ids{options_.calibration.fingers[0].servoId,
                                        options_.calibration.fingers[1].servoId};
  dxl::BusResult<bool> result;
  const auto r = bus_->syncRead(kBusWatchdog.address, kBusWatchdog.size, ids);
  result.status = r.status;
  if (r.ok()) {
    result.value =
        r.value[0].data[0] == kBusWatchdogFired || r.value[1].data[0] == kBusWatchdogFired;
  }
  return result;
}

dxl::BusStatus SerialServoLink::armBusWatchdog() {
  const std::array<std::uint8_t, 2> ids{options_.calibration.fingers[0].servoId,
                                        options_.calibration.fingers[1].servoId};
  const auto units = static_cast<std::uint8_t>(busWatchdogUnits());
  for (const std::uint8_t value : {std::uint8_t{0}, units}) {
    if (value == 0 && units == 0) continue;  // written once below
    const std::array<dxl::SyncWriteEntry, 2> entries{dxl::SyncWriteEntry{ids[0], {value}},
                                                     dxl::SyncWriteEntry{ids[1], {value}}};
    if (auto s = bus_->syncWrite(kBusWatchdog.address, kBusWatchdog.size, entries); !s.ok()) {
      return s;
    }
  }
  // SYNC WRITE gets no reply: read it back, so a servo that ignored it is not trusted to stop.
  const auto r = bus_->syncRead(kBusWatchdog.address, kBusWatchdog.size, ids);
  if (!r.ok()) return r.status;
  for (std::size_t i = 0; i < 2; ++i) {
    if (r.value[i].data[0] != units) {
      return {dxl::BusError::kBadReply, ids[i], 0,
              "servo " + std::to_string(ids[i]) + " reads Bus Watchdog " +
                  std::to_string(r.value[i].data[0]) + " after it was set to " +
                  std::to_string(units)};
    }
  }
  return {};
}

void SerialServoLink::close() {
  servos_.reset();
  bus_.reset();
}

}  // namespace ballcloth::device
