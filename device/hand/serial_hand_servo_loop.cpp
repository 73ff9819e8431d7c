// SerialHand's servo thread (serial_hand.h): the control loop at servoRateHz and the link watch.
#include <algorithm>
#include <string>

#include "device/common/thread_priority.h"
#include "device/hand/serial_hand.h"
#include "device/hand/serial_servo_link.h"

namespace ballcloth::device {

namespace {
constexpr double kBusWatchdogCheckIntervalS = 1.0;

std::string milliseconds(double s) { return std::to_string(static_cast<long>(s * 1000.0)) + " ms"; }
}  // namespace

void SerialHand::servoLoop() {
  raiseToRealtimePriority(options_.realtimePriority);  // best effort: see thread_priority.h
  const double periodS = 1.0 / options_.servoRateHz;
  double nextS = timeS();
  double nextAttemptS = 0.0;
  double lastGoodS = timeS();
  double nextWatchdogCheckS = lastGoodS + kBusWatchdogCheckIntervalS;
  double doubtSinceS = -1.0;  // start of the current spell without a good reply, or < 0
  while (!stop_) {
    const double now = timeS();
    if (!servo_->isOpen()) {
      if (now >= nextAttemptS) {
        const bool opened = servo_->open().ok();
        nextAttemptS = now + options_.reconnectIntervalS;
        std::lock_guard lock(mutex_);
        if (opened) {
          status_.servoLink = LinkState::kUp;
          status_.message = servoPortName() + " is back; torque stays off until turned on";
          servoTorqueOn_ = false;
          safety_.reset(now, lastPresentMm_);
          lastGoodS = now;
          doubtSinceS = -1.0;
        }
      }
    } else {
      servoTick(now);
      const double after = timeS();  // a failing tick takes the bus timeouts
      double spellS = -1.0;          // a doubtful spell that just ended, s
      {
        std::lock_guard lock(mutex_);
        if (status_.servoLink == LinkState::kUp) {
          if (doubtSinceS >= 0.0) {
            spellS = after - lastGoodS;
            if (status_.message == doubtMessage(servoPortName())) status_.message.clear();
          }
          doubtSinceS = -1.0;
          lastGoodS = after;
        } else if (status_.servoLink == LinkState::kConnecting) {
          if (doubtSinceS < 0.0) {
            doubtSinceS = now;
            // Said at once, so a person sees the silence long before it could count as a loss.
            status_.message = doubtMessage(servoPortName());
          }
          if (after - lastGoodS > options_.servoTimeoutS) {
            noteLoss(status_.servoLink,
                     portMessage(HandLink::kServoBus, options_.ports.servoPort,
                                 "no reply for " + milliseconds(after - lastGoodS) + " (limit " +
                                     milliseconds(options_.servoTimeoutS) + ")"));
            servoTorqueOn_ = false;
            servo_->close();
          }
        }
      }
      // After a spell of late or missing replies, and once a second anyway: did the servos' own
      // watchdog stop them meanwhile?
      if (servo_->isOpen() && options_.busWatchdogS > 0.0 &&
          (spellS >= 0.0 || after >= nextWatchdogCheckS)) {
        checkBusWatchdog(std::max(spellS, 0.0));
        nextWatchdogCheckS = after + kBusWatchdogCheckIntervalS;
      }
    }
    nextS += periodS;
    std::unique_lock lock(mutex_);
    while (!stop_ && !torqueRequestPending_ && beforeHandTime(nextS)) {
      waitUntilHandTime(lock, servoWake_, nextS);
    }
    torqueRequestPending_ = false;
    // After a stall of more than a second the loop picks up from now rather than catching up.
    if (timeS() > nextS + 1.0) nextS = timeS();
  }
}

// A fired Bus Watchdog means the servos stopped by themselves: a real fault (no instruction
// reached them for busWatchdogS), so the torque goes off, latched, naming it; the watchdog is
// cleared and armed again so that the operator's setTorque(true) can drive them. A failed check
// counts as a doubtful exchange like any other.
void SerialHand::checkBusWatchdog(double spellS) {
  const auto fired = servo_->busWatchdogFired();
  if (!fired.ok()) {
    std::lock_guard lock(mutex_);
    if (status_.servoLink == LinkState::kUp) status_.servoLink = LinkState::kConnecting;
    return;
  }
  if (!fired.value) return;
  servo_->servos().setTorque(false);
  const dxl::BusStatus rearmed = servo_->armBusWatchdog();
  std::string cause = "servo bus watchdog: no instruction reached the servos for more than " +
                      milliseconds(servo_->busWatchdogUnits() * 0.02) + " and they stopped";
  if (spellS > 0.0) cause += " (the host saw no reply for " + milliseconds(spellS) + ")";
  if (!rearmed.ok()) cause += "; re-arming it failed: " + rearmed.message;
  std::lock_guard lock(mutex_);
  servoTorqueOn_ = false;
  safety_.fault(cause);
  status_.message = cause;
  wake_.notify_all();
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
      noteLoss(status_.servoLink,
               portMessage(HandLink::kServoBus, options_.ports.servoPort, s.message));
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
  const double readStartS = timeS();
  const auto present = servos.presentMm();
  const double roundTripMs = (timeS() - readStartS) * 1000.0;
  {
    std::lock_guard lock(mutex_);
    noteRoundTrip(roundTripMs);
  }
  if (!present.ok()) return fail(present.status);
  std::lock_guard lock(mutex_);
  lastPresentMm_ = present.value;
  if (status_.servoLink != LinkState::kUp) {
    status_.servoLink = LinkState::kUp;
  }
}

}  // namespace ballcloth::device
