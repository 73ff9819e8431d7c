#include "device/common/thread_priority.h"

#include <pthread.h>
#include <sched.h>

namespace ballcloth::device {

bool raiseToRealtimePriority(int priority) {
  if (priority < 1 || priority > 99) return false;
  sched_param param{};
  param.sched_priority = priority;
  return pthread_setschedparam(pthread_self(), SCHED_FIFO, &param) == 0;
}

}  // namespace ballcloth::device
