// The servo bus as the fingertip set-up page uses it from its background tasks: opened on first use
// at the context's port and baud, kept open between steps (torque stays on while the operator
// levels the cloth), one task at a time under its mutex, until close() lets the fingertips go.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <utility>

#include "device/dynamixel/bus_client.h"
#include "device/dynamixel/fingertip_servos.h"
#include "device/dynamixel/fingertip_zeroing.h"

namespace ballcloth::widgets {

class ServoSession {
 public:
  // Runs f(FingertipZeroing&) with the bus open at port and baud under the calibration given;
  // returns f's result, or sets *failure when the port cannot be opened.
  template <class F>
  auto with(const std::string& port, int baud, const device::dxl::FingertipCalibration& calibration,
            device::TransportStatus* failure, F&& f)
      -> decltype(f(std::declval<device::dxl::FingertipZeroing&>())) {
    std::lock_guard lock(mutex_);
    if (device::TransportStatus s = openLocked(port, baud); !s.ok()) {
      *failure = std::move(s);
      return {};
    }
    servos_->setCalibration(calibration);
    return f(*zeroing_);
  }

  // Turns the torque off (the bench left limp, as a hand's disconnect leaves it) and closes the
  // port, after a task under way. A bus that no longer answers is closed all the same.
  void close();
  bool isOpen();

 private:
  device::TransportStatus openLocked(const std::string& port, int baud);

  std::mutex mutex_;
  std::string port_;  // Guarded by mutex_, as the rest.
  int baud_ = 0;
  std::unique_ptr<device::dxl::BusClient> bus_;
  std::unique_ptr<device::dxl::FingertipServos> servos_;
  std::unique_ptr<device::dxl::FingertipZeroing> zeroing_;
};

}  // namespace ballcloth::widgets
