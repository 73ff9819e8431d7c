#include "widgets/common/background_tasks.h"

#include <algorithm>

namespace ballcloth::widgets {

BackgroundTasks::~BackgroundTasks() {
  for (Task& task : threads_) {
    if (task.progress) task.progress->cancel();
  }
  for (Task& task : threads_) {
    task.thread->wait();
    delete task.thread;
  }
}

void BackgroundTasks::forget(QThread* thread) {
  threads_.erase(std::remove_if(threads_.begin(), threads_.end(),
                                [thread](const Task& task) { return task.thread == thread; }),
                 threads_.end());
}

}  // namespace ballcloth::widgets
