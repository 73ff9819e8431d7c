#include "app/gui/ui_thread_priority.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace ballcloth::gui {
namespace {

// Linux keeps niceness per thread: PRIO_PROCESS with a thread id sets that thread's alone.
bool setThisThreadsNice(int nice) {
  return setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), nice) == 0;
}

}  // namespace

bool raiseUiThreadPriority() { return setThisThreadsNice(kUiThreadNice); }

void useOrdinaryThreadPriority() {
  if (getpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid))) < 0) setThisThreadsNice(0);
}

}  // namespace ballcloth::gui
