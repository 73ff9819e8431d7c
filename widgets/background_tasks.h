// Runs work off the UI thread and hands the result back on it. Each task gets a QThread of its own
// (fits and file reads are rare and long, a pool would buy nothing); the result is delivered
// through a queued connection to the owner, so `done` runs on the owner's thread. The destructor
// waits for unfinished tasks and drops their results, so a widget can own one and be deleted at
// any time without a thread outliving the data it writes to.
#pragma once

#include <QObject>
#include <QThread>
#include <memory>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

namespace ballcloth::widgets {

class BackgroundTasks : public QObject {
  Q_OBJECT

 public:
  explicit BackgroundTasks(QObject* parent = nullptr) : QObject(parent) {}
  ~BackgroundTasks() override;

  // work() runs on a new thread; done(result) runs later on this object's thread.
  template <class Work, class Done>
  void run(Work work, Done done) {
    using Result = std::invoke_result_t<Work&>;
    auto result = std::make_shared<std::optional<Result>>();
    QThread* thread = QThread::create(
        [result, work = std::move(work)]() mutable { result->emplace(work()); });
    threads_.push_back(thread);
    connect(thread, &QThread::finished, this, [this, thread, result, done = std::move(done)]() mutable {
      forget(thread);
      thread->deleteLater();
      if (*result) done(std::move(**result));
    });
    thread->start();
  }

  int running() const { return static_cast<int>(threads_.size()); }

 private:
  void forget(QThread* thread);

  std::vector<QThread*> threads_;
};

}  // namespace ballcloth::widgets
