#include "tests/support/manual_clock.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace ballcloth::device {

double ManualClock::nowS() const {
  std::lock_guard lock(mutex_);
  return nowS_;
}

void ManualClock::waitUntil(std::unique_lock<std::mutex>& lock, std::condition_variable& cv,
                            double deadlineS) {
  std::uint64_t id = 0;
  {
    // Checking the time and registering in one step: a move of the time either comes before (and
    // the wait is skipped) or finds this waiter and, taking the waiter's mutex, notifies it only
    // once it waits, so no wakeup is lost.
    std::lock_guard self(mutex_);
    if (auto_) nowS_ = std::max(nowS_, deadlineS);
    if (nowS_ >= deadlineS) return;
    id = nextId_++;
    waiters_.push_back({id, lock.mutex(), &cv, deadlineS});
  }
  registered_.notify_all();
  cv.wait(lock);
  std::lock_guard self(mutex_);
  std::erase_if(waiters_, [&](const Waiter& w) { return w.id == id; });
}

void ManualClock::moveTo(double tS, bool all) {
  std::vector<Waiter> due;
  {
    std::lock_guard self(mutex_);
    nowS_ = std::max(nowS_, tS);
    for (const Waiter& w : waiters_) {
      if (all || w.deadlineS <= nowS_) due.push_back(w);
    }
  }
  for (const Waiter& w : due) {
    { std::lock_guard wait(*w.mutex); }
    w.cv->notify_all();
  }
}

void ManualClock::advance(double dtS) {
  if (!(dtS >= 0.0)) throw std::invalid_argument("a manual clock only moves forward");
  moveTo(nowS() + dtS, true);
}

std::size_t ManualClock::waitingLocked() const {
  return static_cast<std::size_t>(std::count_if(
      waiters_.begin(), waiters_.end(), [&](const Waiter& w) { return w.deadlineS > nowS_; }));
}

std::size_t ManualClock::waiting() const {
  std::lock_guard lock(mutex_);
  return waitingLocked();
}

bool ManualClock::runFor(double dtS, std::size_t threads, std::chrono::milliseconds wallBound) {
  if (!(dtS >= 0.0)) throw std::invalid_argument("a manual clock only moves forward");
  const auto giveUp = std::chrono::steady_clock::now() + wallBound;
  const double endS = nowS() + dtS;
  while (true) {
    double nextS = endS;
    {
      std::unique_lock self(mutex_);
      // Every counted thread waits with a deadline ahead: none of them can move before the time.
      if (!registered_.wait_until(self, giveUp, [&] { return waitingLocked() >= threads; })) {
        return false;
      }
      if (nowS_ >= endS) return true;
      for (const Waiter& w : waiters_) {
        if (w.deadlineS > nowS_) nextS = std::min(nextS, w.deadlineS);
      }
    }
    moveTo(nextS, false);
  }
}

void ManualClock::autoAdvance(bool on) {
  {
    std::lock_guard self(mutex_);
    auto_ = on;
  }
  if (on) moveTo(nowS(), true);
}

}  // namespace ballcloth::device
