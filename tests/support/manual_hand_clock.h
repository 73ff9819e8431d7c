// ManualHandClock: a HandClock (device/hand/hand_clock.h) that stands still until the test moves
// it. A hand thread waiting on it sleeps until advance() passes its deadline (or it is notified as
// usual), so a test decides exactly how much time a hand sees and checks timing logic without
// depending on how fast the machine runs.
#pragma once

#include <mutex>
#include <vector>

#include "device/hand/hand_clock.h"

namespace ballcloth::device {

class ManualHandClock final : public HandClock {
 public:
  explicit ManualHandClock(double startS = 0.0) : nowS_(startS) {}

  double nowS() const override;
  void waitUntil(std::unique_lock<std::mutex>& lock, std::condition_variable& cv,
                 double deadlineS) override;

  // Moves the time on by dtS (>= 0) and wakes every waiter so it can look at the new time.
  void advance(double dtS);

 private:
  struct Waiter {
    std::mutex* mutex;
    std::condition_variable* cv;
  };

  mutable std::mutex mutex_;
  double nowS_;                  // guarded by mutex_
  std::vector<Waiter> waiters_;  // guarded by mutex_
};

}  // namespace ballcloth::device
