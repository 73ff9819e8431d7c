#include "widgets/setup/servo_session.h"

#include "device/transport/open_transport.h"

namespace ballcloth::widgets {

void ServoSession::close() {
  std::lock_guard lock(mutex_);
  if (servos_) servos_->setTorque(false);
  zeroing_.reset();
  servos_.reset();
  bus_.reset();
  port_.clear();
  baud_ = 0;
}

bool ServoSession::isOpen() {
  std::lock_guard lock(mutex_);
  return bus_ != nullptr;
}

device::TransportStatus ServoSession::openLocked(const std::string& port, int baud) {
  if (bus_ && port == port_ && baud == baud_ && bus_->transport().lastError().ok()) return {};
  zeroing_.reset();
  servos_.reset();
  bus_.reset();
  if (port.empty()) return {device::TransportError::kNotOpen, "no servo port chosen"};
  auto transport = device::makeTransport(port);
  if (device::TransportStatus s = transport->open(baud); !s.ok()) return s;
  bus_ = std::make_unique<device::dxl::BusClient>(std::move(transport));
  servos_ =
      std::make_unique<device::dxl::FingertipServos>(*bus_, device::dxl::FingertipCalibration{});
  zeroing_ = std::make_unique<device::dxl::FingertipZeroing>(*servos_);
  port_ = port;
  baud_ = baud;
  return {};
}

}  // namespace ballcloth::widgets
