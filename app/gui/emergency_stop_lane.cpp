#include "app/gui/emergency_stop_lane.h"

#include <utility>

#include "device/hand/thread_priority.h"

namespace ballcloth::gui {
namespace {

// Below the serial hand's own threads (10), which carry the stop to the servos.
constexpr int kLanePriority = 9;

}  // namespace

EmergencyStopLane::EmergencyStopLane(Done done)
    : done_(std::move(done)), thread_([this] { loop(); }) {}

EmergencyStopLane::~EmergencyStopLane() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void EmergencyStopLane::setHand(device::Hand* hand) {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [this] { return !stopping_; });
  hand_ = hand;
}

void EmergencyStopLane::trigger() {
  {
    std::lock_guard lock(mutex_);
    requested_ = true;
  }
  wake_.notify_all();
}

void EmergencyStopLane::loop() {
  device::raiseToRealtimePriority(kLanePriority);
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return requested_ || quit_; });
    if (!requested_) return;  // quit with nothing left to stop
    requested_ = false;
    device::Hand* hand = hand_;
    stopping_ = hand != nullptr;
    lock.unlock();
    std::optional<device::HandStatus> status;
    if (hand != nullptr) {
      hand->emergencyStop();
      status = hand->status();
    }
    lock.lock();
    stopping_ = false;
    idle_.notify_all();
    lock.unlock();
    done_(std::move(status));
    lock.lock();
  }
}

}  // namespace ballcloth::gui
