// ManualClock: a Clock (device/common/clock.h) that stands still until the test moves
// it. A thread waiting on it sleeps until the time passes its deadline (or it is notified as
// usual), so a test decides exactly how much time a hand sees and checks timing logic without
// depending on how fast the machine runs.
//
// Three ways to move it:
//   - advance(dt): the time jumps by dt and every waiter looks at the new time;
//   - runFor(dt, threads): the test lets dt of time pass in which `threads` threads (a hand's own)
//     run, as a discrete-event simulation: whenever all of them wait on this clock, the time jumps
//     to the earliest deadline among them (never past the end), so every thread sees each of its
//     deadlines come, in order, whatever the load on the machine;
//   - autoAdvance(true): a wait never blocks on the time, it moves the time to its deadline. For
//     code that waits on the test's own thread (a bus client's reply timeout), and to let a hand's
//     threads run to their stop at teardown.
// "Waits on this clock" means: blocked in waitUntil() with a deadline still ahead. The threads
// counted must wait on nothing else for long (every wait of theirs goes through this clock), and
// nothing but the clock and the test may wake them, or runFor() could count a thread as waiting
// that is about to run.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <vector>

#include "device/common/clock.h"

namespace ballcloth::device {

class ManualClock final : public Clock {
 public:
  explicit ManualClock(double startS = 0.0) : nowS_(startS) {}

  double nowS() const override;
  void waitUntil(std::unique_lock<std::mutex>& lock, std::condition_variable& cv,
                 double deadlineS) override;

  // Moves the time on by dtS (>= 0) and wakes every waiter so it can look at the new time.
  void advance(double dtS);

  // Lets dtS (>= 0) of time pass while `threads` threads run on this clock (see above). Returns
  // once the time is dtS later and all of them wait again, true; false when they did not all come
  // back to waiting within wallBound of real time (a ceiling for a thread that hangs, never a time
  // to sit out).
  bool runFor(double dtS, std::size_t threads,
              std::chrono::milliseconds wallBound = std::chrono::seconds(20));

  // While on, waitUntil() moves the time to its deadline (if later) and returns at once. Turning it
  // on wakes the threads that wait now.
  void autoAdvance(bool on);

  // Threads blocked in waitUntil() with their deadline still ahead.
  std::size_t waiting() const;

 private:
  struct Waiter {
    std::uint64_t id;
    std::mutex* mutex;
    std::condition_variable* cv;
    double deadlineS;
  };

  // Sets the time and wakes the waiters whose deadline it reached (all when `all`). Takes mutex_.
  void moveTo(double tS, bool all);
  std::size_t waitingLocked() const;

  mutable std::mutex mutex_;
  std::condition_variable registered_;  // a waiter came in
  double nowS_;                         // guarded by mutex_
  bool auto_ = false;                   // guarded by mutex_
  std::uint64_t nextId_ = 0;            // guarded by mutex_
  std::vector<Waiter> waiters_;         // guarded by mutex_
};

}  // namespace ballcloth::device
