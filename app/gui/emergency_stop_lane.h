// A thread that does nothing but call Hand::emergencyStop(), so that the stop goes to the hand the
// moment the operator asks for it: never queued behind the device thread's slower work (a connect,
// a run's plan, a recording's close) and never waiting on the UI thread, which only wakes it.
// hand.h lets emergencyStop() wait up to 200 ms for the servos; that wait happens here.
//
// The hand it stops is set by the thread that owns the hand (HandWorker), which clears it before
// the hand goes: setHand() waits for a stop under way, so the lane never touches a hand that is
// gone. The lane asks for real-time priority like the hands' own threads (best effort).
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

#include "device/hand/hand.h"

namespace ballcloth::gui {

class EmergencyStopLane {
 public:
  // done runs on the lane's thread after each stop, with the hand's status right after it (empty
  // when there was no hand to stop). It must only hand the status on (a queued call).
  using Done = std::function<void(std::optional<device::HandStatus> status)>;

  explicit EmergencyStopLane(Done done);
  ~EmergencyStopLane();  // joins the thread; a stop under way finishes first
  EmergencyStopLane(const EmergencyStopLane&) = delete;
  EmergencyStopLane& operator=(const EmergencyStopLane&) = delete;

  // The hand to stop from now on (nullptr: none). Waits while a stop of the previous one runs.
  void setHand(device::Hand* hand);
  // Never blocks: wakes the lane, which stops the hand at once. Requests while one runs merge
  // into one more stop.
  void trigger();

 private:
  void loop();

  Done done_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable idle_;
  device::Hand* hand_ = nullptr;  // guarded by mutex_, as the flags
  bool requested_ = false;
  bool stopping_ = false;  // a call into the hand is under way
  bool quit_ = false;
  std::thread thread_;  // last: starts once the state above exists
};

}  // namespace ballcloth::gui
