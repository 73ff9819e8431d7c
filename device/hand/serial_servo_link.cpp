#include "device/hand/serial_servo_link.h"

#include <chrono>

#include "device/hand/serial_hand.h"

namespace ballcloth::device {
namespace {
// Per-attempt reply timeout and retries on the servo bus: a lost link shows within
// servoTimeoutS + 2 x 20 ms of the last good reply.
constexpr dxl::BusOptions kBusOptions{std::chrono::milliseconds(20), 1};
}  // namespace

SerialServoLink::SerialServoLink(const SerialHandOptions& options) : options_(options) {}

SerialServoLink::~SerialServoLink() = default;

std::string SerialServoLink::open() {
  close();
  auto transport = options_.transportFactory(options_.ports.servoPort);
  const TransportStatus opened = transport->open(options_.ports.servoBaud);
  if (!opened.ok()) return opened.message;
  bus_ = std::make_unique<dxl::BusClient>(std::move(transport), kBusOptions);
  servos_ = std::make_unique<dxl::FingertipServos>(*bus_, options_.calibration);
  const auto ping = servos_->ping();
  if (!ping.ok()) {
    const std::string message = "the fingertip servos do not answer (" + ping.status.message +
                                "); check the IDs, the baud rate and the bus power";
    close();
    return message;
  }
  const double travel = options_.safety.travelMm;
  if (const auto limits = servos_->writePositionLimits(-travel, travel); !limits.ok()) {
    const std::string message = "cannot program the servo position limits: " + limits.message;
    close();
    return message;
  }
  return {};
}

void SerialServoLink::close() {
  servos_.reset();
  bus_.reset();
}

}  // namespace ballcloth::device
