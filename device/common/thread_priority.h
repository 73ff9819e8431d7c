// Asks the OS to run the calling thread ahead of ordinary work (SCHED_FIFO at a low real-time
// priority), for the threads that keep a link alive: the serial hand's servo and IMU loops and
// ballcloth-sim's bench loop. On a bench PC that is compiling, copying files or installing
// things, an ordinary thread was measured waking up to a second late, long enough for every link
// watchdog to call a healthy link dead; at real-time priority the same threads woke within about
// 0.15 s. The threads only ever sleep in poll() or on a condition variable between short bursts,
// so they cannot starve the machine (and Linux keeps 5 % of each second for ordinary threads).
//
// Best effort: without the privilege (CAP_SYS_NICE or an rtprio limit) the thread stays as it was
// and the call says so; nothing else changes.
#pragma once

namespace ballcloth::device {

// Priority 1..99 (SCHED_FIFO). Returns whether the OS granted it.
bool raiseToRealtimePriority(int priority);

}  // namespace ballcloth::device
