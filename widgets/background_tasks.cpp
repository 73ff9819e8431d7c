#include "widgets/background_tasks.h"

#include <algorithm>

namespace ballcloth::widgets {

BackgroundTasks::~BackgroundTasks() {
  for (QThread* thread : threads_) {
    thread->wait();
    delete thread;
  }
}

void BackgroundTasks::forget(QThread* thread) {
  threads_.erase(std::remove(threads_.begin(), threads_.end(), thread), threads_.end());
}

}  // namespace ballcloth::widgets
