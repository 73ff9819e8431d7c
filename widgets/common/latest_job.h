// A background job where only the newest request matters: a fit for the geometry being typed, the
// exact plan for the spin rate being dialled, the hand the operator asked for last. request()
// starts the work at once when nothing runs; while a job runs it remembers only the newest request
// (older waiting ones are forgotten), asks the running job to stop through its TaskProgress and
// drops its result, and starts the newest when the running one ends. Results are delivered to
// `done` on the thread that made the LatestJob (through BackgroundTasks' queued connection).
//
// Safe to destroy at any time: the destructor cancels the running job through its TaskProgress,
// waits for it and drops its result, so `done` never runs after the owner is gone. Declare the
// LatestJob after the members `done` touches, so it dies before them. Not thread-safe: call it from
// its owner's thread only.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <utility>

#include "widgets/common/background_tasks.h"

namespace ballcloth::widgets {

template <class Request, class Result>
class LatestJob {
 public:
  // Runs on a worker thread with its own copy of the request. It may report progress and should
  // poll progress.cancelled() if it runs long; a cancelled job still returns a Result.
  using Work = std::function<Result(const Request& request, TaskProgress& progress)>;
  // Runs on the owner's thread with the request the result belongs to.
  using Done = std::function<void(const Request& request, Result result)>;

  LatestJob(Work work, Done done)
      : work_(std::move(work)),
        done_(std::move(done)),
        tasks_(std::make_unique<BackgroundTasks>()) {}
  LatestJob(const LatestJob&) = delete;
  LatestJob& operator=(const LatestJob&) = delete;

  // Starts r, or makes it the one to start when the running job ends (superseding that job).
  void request(Request r) {
    if (!running_) {
      start(std::move(r));
      return;
    }
    pending_ = std::move(r);
    supersedeRunning();
  }

  // Asks the running job to stop and forgets a waiting request. The running job's result is
  // delivered (it says what happened: a cancelled fit reports that it was cancelled), even when a
  // request had superseded it: with that request forgotten, the running one is the newest again.
  void cancel() {
    pending_.reset();
    if (!running_) return;
    supersededRunning_ = false;
    progress_->cancel();
  }

  // Like cancel(), but the running job's result is dropped too: nothing is delivered until the next
  // request().
  void discard() {
    pending_.reset();
    if (running_) supersedeRunning();
  }

  // A job runs (its result may still be dropped) or waits to start.
  bool busy() const { return running_ || pending_.has_value(); }
  bool running() const { return running_; }
  // The running job's progress; null when none runs.
  const TaskProgress* progress() const { return running_ ? progress_.get() : nullptr; }

 private:
  void start(Request r) {
    running_ = true;
    supersededRunning_ = false;
    progress_ = std::make_shared<TaskProgress>();
    auto request = std::make_shared<const Request>(std::move(r));
    tasks_->run([work = work_, request, progress = progress_] { return work(*request, *progress); },
                [this, request](Result result) { finished(*request, std::move(result)); },
                progress_);
  }

  void supersedeRunning() {
    supersededRunning_ = true;
    progress_->cancel();
  }

  void finished(const Request& request, Result result) {
    const bool superseded = supersededRunning_;
    running_ = false;
    supersededRunning_ = false;
    progress_.reset();
    if (pending_) {
      Request next = std::move(*pending_);
      pending_.reset();
      start(std::move(next));
    }
    // Last, with the state settled: done may call request() or cancel().
    if (!superseded) done_(request, std::move(result));
  }

  Work work_;
  Done done_;
  std::optional<Request> pending_;
  std::shared_ptr<TaskProgress> progress_;  // of the running job
  bool running_ = false;
  bool supersededRunning_ = false;  // the running job's result is to be dropped
  // Last: dies first, so no result arrives at members already destroyed.
  std::unique_ptr<BackgroundTasks> tasks_;
};

}  // namespace ballcloth::widgets
