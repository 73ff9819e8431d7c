#include "widgets/setup/servo_session.h"

#include "device/transport/open_transport.h"

namespace ballcloth::widgets {

std::string ServoSession::openLocked(const std::string& port, int baud) {
  if (bus_ && port == port_ && baud == baud_ && bus_->transport().lastError().ok()) return {};
  zeroing_.reset();
  servos_.reset();
  bus_.reset();
  if (port.empty()) return "no servo port chosen";
  auto transport = device::makeTransport(port);
  if (const device::TransportStatus s = transport->open(baud); !s.ok()) return s.message;
  bus_ = std::make_unique<device::dxl::BusClient>(std::move(transport));
  servos_ =
      std::make_unique<device::dxl::FingertipServos>(*bus_, device::dxl::FingertipCalibration{});
  zeroing_ = std::make_unique<device::dxl::FingertipZeroing>(*servos_);
  port_ = port;
  baud_ = baud;
  return {};
}

}  // namespace ballcloth::widgets
