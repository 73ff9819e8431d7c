// Clock: the steady time a hand paces itself by and waits on. It is injectable so that tests
// drive a hand's timing logic (pacing, watchdog timeouts) with a clock they advance themselves,
// instead of racing the speed of the machine they run on. SteadyClock, the default, is
// std::chrono::steady_clock. The serial hand, its Dynamixel bus client and the simulated hand all
// take one, so their reply timeouts and watchdogs run on the time the test decides.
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

// A shared SteadyClock, for hands given no clock.
std::shared_ptr<Clock> steadyClock();

}  // namespace ballcloth::device
