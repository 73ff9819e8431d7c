// Runs work off the UI thread and hands the result back on it. Each task gets a QThread of its own
// (fits and file reads are rare and long, a pool would buy nothing); the result is delivered
// through a queued connection to the owner, so `done` runs on the owner's thread. The destructor
// waits for unfinished tasks and drops their results, so a widget can own one and be deleted at
// any time without a thread outliving the data it writes to. A task may share a TaskProgress with
// its owner: the task stores how far it is and polls whether to stop, the owner reads the one and
// sets the other from the UI thread; the destructor cancels such tasks before it waits for them.
#pragma once

#include <QObject>
#include <QThread>
#include <atomic>
#include <memory>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

namespace ballcloth::widgets {

// Lock-free progress and cancel flag shared by a background task and the UI thread.
class TaskProgress {
 public:
  void set(int done, int total) {
    total_.store(total, std::memory_order_relaxed);
    done_.store(done, std::memory_order_relaxed);
  }
  int done() const { return done_.load(std::memory_order_relaxed); }
  int total() const { return total_.load(std::memory_order_relaxed); }
  void cancel() { cancelled_.store(true, std::memory_order_relaxed); }
  bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }

 private:
  std::atomic<int> done_{0};
  std::atomic<int> total_{0};
  std::atomic<bool> cancelled_{false};
};

class BackgroundTasks : public QObject {
  Q_OBJECT

 public:
  explicit BackgroundTasks(QObject* parent = nullptr) : QObject(parent) {}
  ~BackgroundTasks() override;

  // work() runs on a new thread; done(result) runs later on this object's thread.
  // With progress, the destructor cancels the task before waiting for it.
  template <class Work, class Done>
  void run(Work work, Done done, std::shared_ptr<TaskProgress> progress = nullptr) {
    using Result = std::invoke_result_t<Work&>;
    auto result = std::make_shared<std::optional<Result>>();
    QThread* thread = QThread::create(
        [result, work = std::move(work)]() mutable { result->emplace(work()); });
    threads_.push_back({thread, std::move(progress)});
    connect(thread, &QThread::finished, this, [this, thread, result, done = std::move(done)]() mutable {
      forget(thread);
      thread->deleteLater();
      if (*result) done(std::move(**result));
    });
    thread->start();
  }

  int running() const { return static_cast<int>(threads_.size()); }

 private:
  struct Task {
    QThread* thread = nullptr;
    std::shared_ptr<TaskProgress> progress;
  };

  void forget(QThread* thread);

  std::vector<Task> threads_;
};

}  // namespace ballcloth::widgets
