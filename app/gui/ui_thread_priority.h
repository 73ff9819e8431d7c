// The UI thread first in line on a busy PC. Measured under load, the UI thread was held less by
// its own work than by waiting: for Qt's painting threads (the raster engine fills large areas on
// a thread pool and waits for it) and for the CPU behind other processes' work. A lower niceness
// for the UI thread, set before it starts any thread, puts it and the painting threads it starts
// ahead of ordinary work; the threads that are not the operator's (the device thread and the hands
// and recorder it starts) put themselves back to the ordinary 0, and the render thread to 5.
//
// Best effort, as the hands' real-time priority (device/hand/thread_priority.h): a lower niceness
// needs CAP_SYS_NICE or an RLIMIT_NICE that allows it (e.g. "@dialout - nice -10" in
// /etc/security/limits.conf); without it nothing changes.
#pragma once

namespace ballcloth::gui {

inline constexpr int kUiThreadNice = -10;

// For the calling thread (the UI thread, first thing in main()). Returns whether it was granted.
bool raiseUiThreadPriority();
// The calling thread back at niceness 0 (always allowed: it only gives up priority).
void useOrdinaryThreadPriority();

}  // namespace ballcloth::gui
