// LatestJob: jobs block on gates the test opens, so every interleaving below is forced rather than
// hoped for; the only waits are for the queued result to reach this thread.
#include "widgets/common/latest_job.h"

#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QTest>
#include <QThread>
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <set>
#include <vector>

namespace ballcloth::widgets {
namespace {

constexpr int kDeliveryTimeoutMs = 10000;

// Gates keyed by request: a job for request r blocks until the test opens gate r or the job is
// cancelled. Also records which requests started, and from which thread.
class Gates {
 public:
  int run(int r, TaskProgress& progress) {
    {
      std::lock_guard lock(mutex_);
      started_.push_back(r);
      workerThreads_.insert(QThread::currentThread());
    }
    startedCv_.notify_all();
    std::unique_lock lock(mutex_);
    // The cancel flag is polled (TaskProgress does not notify), every millisecond on the worker.
    while (!open_.contains(r) && !progress.cancelled()) {
      openCv_.wait_for(lock, std::chrono::milliseconds(1));
    }
    if (progress.cancelled()) cancelled_.push_back(r);
    return 10 * r;
  }
  void open(int r) {
    {
      std::lock_guard lock(mutex_);
      open_.insert(r);
    }
    openCv_.notify_all();
  }
  // Blocks until n jobs have started.
  void waitStarted(std::size_t n) {
    std::unique_lock lock(mutex_);
    startedCv_.wait(lock, [&] { return started_.size() >= n; });
  }
  std::vector<int> started() {
    std::lock_guard lock(mutex_);
    return started_;
  }
  std::vector<int> cancelled() {
    std::lock_guard lock(mutex_);
    return cancelled_;
  }
  bool ranOn(QThread* thread) {
    std::lock_guard lock(mutex_);
    return workerThreads_.contains(thread);
  }

 private:
  std::mutex mutex_;
  std::condition_variable openCv_;
  std::condition_variable startedCv_;
  std::set<int> open_;
  std::vector<int> started_;
  std::vector<int> cancelled_;
  std::set<QThread*> workerThreads_;
};

struct Delivered {
  int request = 0;
  int result = 0;
  QThread* thread = nullptr;
};

struct Fixture {
  Gates gates;
  std::vector<Delivered> delivered;
  std::unique_ptr<LatestJob<int, int>> job = std::make_unique<LatestJob<int, int>>(
      [this](const int& r, TaskProgress& p) { return gates.run(r, p); },
      [this](const int& r, int result) {
        delivered.push_back({r, result, QThread::currentThread()});
      });

  bool waitDelivered(std::size_t n) {
    return QTest::qWaitFor([&] { return delivered.size() >= n; }, kDeliveryTimeoutMs);
  }
  bool waitIdle() {
    return QTest::qWaitFor([&] { return !job->busy(); }, kDeliveryTimeoutMs);
  }
};

TEST(LatestJob, RunsOnAWorkerAndDeliversTheResultOnTheOwnersThread) {
  Fixture f;
  f.job->request(4);
  EXPECT_TRUE(f.job->running());
  ASSERT_NE(f.job->progress(), nullptr);
  f.gates.waitStarted(1);
  EXPECT_FALSE(f.gates.ranOn(QThread::currentThread()));
  EXPECT_TRUE(f.delivered.empty()) << "the job is blocked on its gate";
  f.gates.open(4);
  ASSERT_TRUE(f.waitDelivered(1));
  EXPECT_EQ(f.delivered[0].request, 4);
  EXPECT_EQ(f.delivered[0].result, 40);
  EXPECT_EQ(f.delivered[0].thread, QThread::currentThread());
  EXPECT_FALSE(f.job->busy());
  EXPECT_EQ(f.job->progress(), nullptr);
}

// Requests 2, 3 and 4 arrive while 1 runs: 1 is asked to stop and its result is dropped, 2 and 3
// never run, 4 runs once 1 has ended and is the only result delivered.
TEST(LatestJob, OnlyTheNewestWaitingRequestRunsAndSupersededResultsAreDropped) {
  Fixture f;
  f.job->request(1);
  f.gates.waitStarted(1);
  const TaskProgress* first = f.job->progress();
  ASSERT_NE(first, nullptr);
  EXPECT_FALSE(first->cancelled());
  f.job->request(2);
  f.job->request(3);
  f.job->request(4);
  EXPECT_TRUE(first->cancelled()) << "a superseded job is asked to stop";
  EXPECT_TRUE(f.job->busy());
  f.gates.open(4);
  ASSERT_TRUE(f.waitDelivered(1));
  ASSERT_TRUE(f.waitIdle());
  EXPECT_EQ(f.gates.started(), (std::vector<int>{1, 4}));
  ASSERT_EQ(f.delivered.size(), 1u);
  EXPECT_EQ(f.delivered[0].request, 4);
  EXPECT_EQ(f.delivered[0].result, 40);
}

// A cancel is not a supersede: the running job hears it and its result (saying so) is delivered,
// even when a waiting request had superseded it; the waiting request is forgotten.
TEST(LatestJob, CancelStopsTheJobDeliversItsResultAndForgetsTheWaitingRequest) {
  Fixture f;
  f.job->request(1);
  f.gates.waitStarted(1);
  f.job->request(2);  // waits, and supersedes 1
  f.job->cancel();    // forgets 2: 1 is the newest again
  ASSERT_TRUE(f.waitDelivered(1));
  ASSERT_TRUE(f.waitIdle());
  EXPECT_EQ(f.delivered[0].request, 1);
  EXPECT_EQ(f.gates.started(), (std::vector<int>{1}));

  f.job->request(5);
  f.gates.waitStarted(2);
  f.job->cancel();
  ASSERT_TRUE(f.waitDelivered(2));
  EXPECT_EQ(f.delivered[1].request, 5);
  EXPECT_EQ(f.gates.cancelled(), (std::vector<int>{1, 5}));
  EXPECT_EQ(f.gates.started(), (std::vector<int>{1, 5}));
  EXPECT_EQ(f.delivered.size(), 2u);
}

TEST(LatestJob, DiscardDropsTheRunningResultAndTheNextRequestRunsAfterIt) {
  Fixture f;
  f.job->request(1);
  f.gates.waitStarted(1);
  f.job->discard();
  f.job->request(2);  // waits for 1 to end
  EXPECT_EQ(f.gates.started(), (std::vector<int>{1}));
  f.gates.open(2);
  ASSERT_TRUE(f.waitDelivered(1));
  ASSERT_TRUE(f.waitIdle());
  ASSERT_EQ(f.delivered.size(), 1u);
  EXPECT_EQ(f.delivered[0].request, 2);
  EXPECT_EQ(f.gates.started(), (std::vector<int>{1, 2}));
}

// done may start the next job itself (a chain of requests).
TEST(LatestJob, DoneMayRequestAgain) {
  Gates gates;
  std::vector<int> results;
  std::unique_ptr<LatestJob<int, int>> job;
  job = std::make_unique<LatestJob<int, int>>(
      [&](const int& r, TaskProgress& p) { return gates.run(r, p); },
      [&](const int& r, int result) {
        results.push_back(result);
        if (r < 3) job->request(r + 1);
      });
  gates.open(1);
  gates.open(2);
  gates.open(3);
  job->request(1);
  ASSERT_TRUE(
      QTest::qWaitFor([&] { return results.size() == 3 && !job->busy(); }, kDeliveryTimeoutMs));
  EXPECT_EQ(results, (std::vector<int>{10, 20, 30}));
}

// Destroyed mid-job: the job is cancelled and waited for (the destructor returns only after the
// worker has), and its result never reaches the dead owner.
TEST(LatestJob, DestroyingItMidJobCancelsAndWaitsAndDeliversNothing) {
  Fixture f;
  std::atomic<bool> returned{false};
  std::vector<int> done;
  auto job = std::make_unique<LatestJob<int, int>>(
      [&](const int& r, TaskProgress& p) {
        const int result = f.gates.run(r, p);
        returned = true;
        return result;
      },
      [&](const int&, int result) { done.push_back(result); });
  job->request(7);
  job->request(8);  // waiting: must never start
  f.gates.waitStarted(1);
  job.reset();
  EXPECT_TRUE(returned.load()) << "the destructor returned before the worker did";
  EXPECT_EQ(f.gates.cancelled(), (std::vector<int>{7}));
  QCoreApplication::processEvents();
  QCoreApplication::sendPostedEvents();
  EXPECT_TRUE(done.empty());
  EXPECT_EQ(f.gates.started(), (std::vector<int>{7}));
}

}  // namespace
}  // namespace ballcloth::widgets
