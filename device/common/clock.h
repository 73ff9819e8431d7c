// Clock: the steady time the device layers pace themselves by, wait on and time out on: every
// hand (hand time, its threads' pacing and watchdogs), the Dynamixel bus client's reply timeouts
// and the IMU set-up's listening windows. It is injectable so that tests drive that timing logic
// with a clock they advance themselves (tests/support/manual_clock.h) instead of racing the speed
// of the machine they run on. SteadyClock, the default, is std::chrono::steady_clock.
#pragma once

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>

namespace ballcloth::device {

class Clock {
 public:
  virtual ~Clock() = default;

  // Monotonic seconds from an arbitrary origin.
  virtual double nowS() const = 0;
  // Called and returns with lock held, lock being the mutex the caller's condition is guarded by.
  // Blocks until nowS() >= deadlineS, a notification on cv, or a spurious wakeup, like
  // condition_variable::wait_until: callers re-check their own condition in a loop.
  virtual void waitUntil(std::unique_lock<std::mutex>& lock, std::condition_variable& cv,
                         double deadlineS) = 0;

  // What is left until deadlineS, whole milliseconds rounded up (a Transport read's timeout), 0
  // once it has passed. A microsecond of slack keeps 0.015 s from becoming 16 ms.
  std::chrono::milliseconds msUntil(double deadlineS) const;
};

class SteadyClock final : public Clock {
 public:
  double nowS() const override;
  void waitUntil(std::unique_lock<std::mutex>& lock, std::condition_variable& cv,
                 double deadlineS) override;
};

// A shared SteadyClock, for whoever is given no clock.
std::shared_ptr<Clock> steadyClock();

}  // namespace ballcloth::device
