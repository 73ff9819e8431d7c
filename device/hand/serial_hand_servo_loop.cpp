// SerialHand's servo thread (serial_hand.h): the control loop at servoRateHz and the link watch.
#include <chrono>

#include "device/hand/serial_hand.h"
#include "device/hand/serial_servo_link.h"

namespace ballcloth::device {

void SerialHand::servoLoop() {
  const auto period = std::chrono::duration<double>(1.0 / options_.servoRateHz);
  auto next = std::chrono::steady_clock::now();
  double nextAttemptS = 0.0;
  double lastGoodS = timeS();
  while (!stop_) {
    const double now = timeS();
    if (!servo_->isOpen()) {
      if (now >= nextAttemptS) {
        const std::string e = servo_->open();
        nextAttemptS = now + options_.reconnectIntervalS;
        std::lock_guard lock(mutex_);
        if (e.empty()) {
          status_.servoLink = LinkState::kUp;
          status_.message = "servo bus on " + options_.ports.servoPort +
                            " is back; torque stays off until turned on";
          servoTorqueOn_ = false;
          safety_.reset(now, lastPresentMm_);
          lastGoodS = now;
        }
      }
    } else {
      servoTick(now);
      const double after = timeS();  // a failing tick takes the bus timeouts
      std::lock_guard lock(mutex_);
      if (status_.servoLink == LinkState::kUp) {
        lastGoodS = after;
      } else if (status_.servoLink == LinkState::kConnecting &&
                 after - lastGoodS > options_.servoTimeoutS) {
        noteLoss(
            status_.servoLink,
            portMessage("servo bus", options_.ports.servoPort,
                        "no reply for " + std::to_string(int((after - lastGoodS) * 1000)) + " ms"),
            after);
        servoTorqueOn_ = false;
        servo_->close();
      }
    }
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
    std::unique_lock lock(mutex_);
    wake_.wait_until(lock, next, [this] { return stop_.load() || torqueRequestPending_; });
    torqueRequestPending_ = false;
    if (std::chrono::steady_clock::now() > next + std::chrono::seconds(1))
      next = std::chrono::steady_clock::now();
  }
}

// One control step. A failed exchange moves the link from kUp to kConnecting ("in doubt");
// servoLoop() declares it lost once in doubt for longer than servoTimeoutS, or at once when the
// transport itself failed.
void SerialHand::servoTick(double nowS) {
  HandTargets targets;  // copied out, so the caller's function runs without the lock
  {
    std::lock_guard lock(mutex_);
    targets = targets_;
  }
  // A throwing function gives NaN: holds the command and starves the watchdog.
  const Eigen::Vector2d desired = targets.desiredAt(nowS);
  Eigen::Vector2d cmd;
  bool allowed = false;
  bool torqueNow = false;
  {
    std::lock_guard lock(mutex_);
    cmd = safety_.limitCommand(nowS, desired);
    allowed = safety_.update(nowS);
    lastCmdMm_ = cmd;
    torqueNow = servoTorqueOn_;
  }
  dxl::FingertipServos& servos = servo_->servos();
  auto fail = [&](const dxl::BusStatus& s) {
    std::lock_guard lock(mutex_);
    if (s.error == dxl::BusError::kTransport) {
      noteLoss(status_.servoLink, portMessage("servo bus", options_.ports.servoPort, s.message),
               nowS);
      servoTorqueOn_ = false;
      servo_->close();
    } else if (status_.servoLink == LinkState::kUp) {
      status_.servoLink = LinkState::kConnecting;
    }
  };
  if (allowed != torqueNow) {
    // Torque on: the servo holds its present position first, so the goal goes out right after.
    const dxl::BusStatus s = servos.setTorque(allowed);
    if (!s.ok()) return fail(s);
    {
      std::lock_guard lock(mutex_);
      servoTorqueOn_ = allowed;
      torqueNow = allowed;
    }
    wake_.notify_all();
  }
  if (torqueNow) {
    if (const dxl::BusStatus s = servos.setGoalsMm(cmd); !s.ok()) return fail(s);
  }
  const auto present = servos.presentMm();
  if (!present.ok()) return fail(present.status);
  std::lock_guard lock(mutex_);
  lastPresentMm_ = present.value;
  if (status_.servoLink != LinkState::kUp) {
    status_.servoLink = LinkState::kUp;
  }
}

// The IMU's output interval, measured over the last second's sets (not their count, so that it is

}  // namespace ballcloth::device
