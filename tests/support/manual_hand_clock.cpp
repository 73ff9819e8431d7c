#include "tests/support/manual_hand_clock.h"

#include <algorithm>
#include <stdexcept>

namespace ballcloth::device {

double ManualHandClock::nowS() const {
  std::lock_guard lock(mutex_);
  return nowS_;
}

void ManualHandClock::waitUntil(std::unique_lock<std::mutex>& lock, std::condition_variable& cv,
                                double deadlineS) {
  {
    // Checking the time and registering in one step: an advance() either comes before (and the
    // wait is skipped) or finds this waiter and, taking the waiter's mutex, notifies it only once
    // it waits, so no wakeup is lost.
    std::lock_guard self(mutex_);
    if (nowS_ >= deadlineS) return;
    waiters_.push_back({lock.mutex(), &cv});
  }
  cv.wait(lock);
  std::lock_guard self(mutex_);
  const auto it = std::find_if(waiters_.begin(), waiters_.end(),
                               [&](const Waiter& w) { return w.cv == &cv; });
  if (it != waiters_.end()) waiters_.erase(it);
}

void ManualHandClock::advance(double dtS) {
  if (!(dtS >= 0.0)) throw std::invalid_argument("a manual clock only moves forward");
  std::vector<Waiter> waiters;
  {
    std::lock_guard self(mutex_);
    nowS_ += dtS;
    waiters = waiters_;
  }
  for (const Waiter& w : waiters) {
    { std::lock_guard wait(*w.mutex); }
    w.cv->notify_all();
  }
}

}  // namespace ballcloth::device
