#include "app/gui/hand_worker.h"

#include <utility>

#include "app/gui/emergency_stop_lane.h"
#include "app/gui/ui_thread_priority.h"
#include "device/hand/playback.h"
#include "device/run/run_summary_record.h"

namespace ballcloth::gui {

HandWorker::HandWorker(EmergencyStopLane& lane, std::function<void()> wake,
                       std::chrono::milliseconds poll)
    : lane_(lane), wake_(std::move(wake)), poll_(poll), thread_([this] { loop(); }) {}

HandWorker::~HandWorker() {
  post([this] { dropHand(); });
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  wakeWorker_.notify_all();
  thread_.join();
}

void HandWorker::post(std::function<void()> task) {
  {
    std::lock_guard lock(mutex_);
    tasks_.push_back(std::move(task));
  }
  wakeWorker_.notify_all();
}

void HandWorker::supersede(long generation) {
  std::lock_guard lock(mutex_);
  latestConnect_ = std::max(latestConnect_, generation);
}

void HandWorker::connect(long generation, device::HandOptions options) {
  supersede(generation);
  post([this, generation, options = std::move(options)] {
    const auto wanted = [&] {
      std::lock_guard lock(mutex_);
      return generation == latestConnect_;
    };
    if (!wanted()) return;  // a newer connect or a disconnect came first
    if (const long dropped = dropHand()) report(hand_event::Disconnected{dropped, false});
    device::HandCreation created = device::createHand(options);
    device::ConnectFailure failure = std::move(created.failure);
    if (created.hand) failure = created.hand->connect();
    if (!failure.ok()) {
      report(hand_event::ConnectFailed{generation, std::move(failure)});
      return;
    }
    if (!wanted()) return;  // created.hand disconnects as it goes
    hand_ = std::move(created.hand);
    handGeneration_ = generation;
    replayGeneration_ = -1;
    lane_.setHand(hand_.get());
    report(hand_event::Connected{generation, hand_.get(), options});
    reportStatus();
  });
}

void HandWorker::disconnect() {
  post([this] { report(hand_event::Disconnected{dropHand(), true}); });
}

void HandWorker::setTorque(bool on) {
  post([this, on] {
    if (hand_) hand_->setTorque(on);
    report(hand_event::TorqueSet{on});
    reportStatus();
  });
}

void HandWorker::clearEmergencyStop() {
  post([this] {
    if (hand_) hand_->clearEmergencyStop();
    report(hand_event::StopCleared{});
    reportStatus();
  });
}

void HandWorker::startRun(device::RunOptions options) {
  post([this, options = std::move(options)] {
    if (!hand_ || (run_ && !run_->done())) {
      // The owner checks both before it asks; a disconnect or another run got here first.
      report(hand_event::RunStartFailed{{device::RunFailureCode::kAlreadyStarted},
                                        hand_ ? "a run is already going" : "no hand"});
      return;
    }
    run_ = std::make_unique<device::RunController>(*hand_, options);
    if (std::string error = run_->start(); !error.empty()) {
      report(hand_event::RunStartFailed{run_->failure(), std::move(error)});
      run_.reset();
      return;
    }
    recordingReported_ = false;
    report(hand_event::RunStarted{run_->plan()});
    reportStatus();
  });
}

void HandWorker::stopRun() {
  post([this] {
    if (!run_ || run_->done()) return;
    run_->stop();
    finishRun();
  });
}

void HandWorker::finishRun() {
  const bool failed = run_->state() == device::RunState::kFailed;
  report(hand_event::RunEnded{failed, run_->failure(), run_->error(), run_->sessionDir(),
                              device::toSessionSummary(run_->summary())});
  reportStatus();
}

long HandWorker::dropHand() {
  if (!hand_) return 0;
  if (run_ && !run_->done()) {
    run_->stop();
    finishRun();
  }
  run_.reset();  // holds the hand and closes the session while the hand still exists
  lane_.setHand(nullptr);
  hand_->disconnect();
  hand_.reset();
  return handGeneration_;
}

void HandWorker::loop() {
  // Started by the UI thread, which may run ahead of ordinary work: this one, and the hand's and
  // the recorder's threads it starts, are ordinary work (the serial hand raises its own).
  useOrdinaryThreadPriority();
  using Clock = std::chrono::steady_clock;
  Clock::time_point nextPoll = Clock::now() + poll_;
  std::unique_lock lock(mutex_);
  while (true) {
    wakeWorker_.wait_until(lock, nextPoll, [this] { return quit_ || !tasks_.empty(); });
    if (!tasks_.empty()) {
      std::function<void()> task = std::move(tasks_.front());
      tasks_.pop_front();
      lock.unlock();
      task();
      lock.lock();
    } else if (quit_) {
      return;
    }
    if (Clock::now() < nextPoll) continue;
    lock.unlock();
    pollHand();
    lock.lock();
    // After a late poll the next one is a period away, not due at once.
    nextPoll = std::max(nextPoll + poll_, Clock::now());
  }
}

void HandWorker::pollHand() {
  if (!hand_) return;
  if (device::Playback* p = hand_->playback()) {
    pollPlayback(*p);
  } else if (run_ && !run_->done()) {
    std::vector<device::SessionRow> rows = run_->poll();
    if (!rows.empty()) reportRows(std::move(rows), true);
    if (!recordingReported_ && !run_->sessionDir().empty()) {
      recordingReported_ = true;
      report(hand_event::RecordingStarted{run_->sessionDir()});
    }
    if (run_->done()) finishRun();
  } else {
    samples_.clear();
    truth_.clear();
    hand_->takeSamplesWithTruth(samples_, truth_);
    if (!samples_.empty()) {
      std::vector<device::SessionRow> rows;
      rows.reserve(samples_.size());
      for (std::size_t i = 0; i < samples_.size(); ++i) {
        device::BenchRow bench;
        bench.sample = samples_[i];
        rows.emplace_back(std::move(bench), std::move(truth_[i]));
      }
      reportRows(std::move(rows), false);
    }
  }
  reportStatus();
}

void HandWorker::pollPlayback(device::Playback& playback) {
  const long generation = playback.generation();
  std::vector<device::SessionRow> rows;
  playback.takeRows(rows);  // the recorded rows, with the Xcr and Xce of the recording
  if (generation != replayGeneration_ || playback.generation() != generation) {
    replayGeneration_ = playback.generation();
    report(hand_event::ReplayRestarted{});
  }
  if (!rows.empty()) reportRows(std::move(rows), true);
}

void HandWorker::report(HandEvent event) {
  bool wake = false;
  {
    std::lock_guard lock(mutex_);
    report_.events.push_back(std::move(event));
    wake = !wakePending_;
    wakePending_ = true;
  }
  if (wake) wake_();
}

void HandWorker::reportRows(std::vector<device::SessionRow> rows, bool hasReference) {
  bool wake = false;
  {
    std::lock_guard lock(mutex_);
    auto* last =
        report_.events.empty() ? nullptr : std::get_if<hand_event::Rows>(&report_.events.back());
    if (last != nullptr && last->hasReference == hasReference) {
      last->rows.insert(last->rows.end(), rows.begin(), rows.end());
    } else {
      report_.events.emplace_back(hand_event::Rows{std::move(rows), hasReference});
    }
    wake = !wakePending_;
    wakePending_ = true;
  }
  if (wake) wake_();
}

void HandWorker::reportStatus() {
  if (!hand_) return;
  device::HandStatus status = hand_->status();
  std::optional<device::SessionController> loop;
  if (run_ && run_->feedback() != nullptr) loop = run_->feedback()->status();
  bool wake = false;
  {
    std::lock_guard lock(mutex_);
    report_.status = std::move(status);
    if (loop) report_.loop = std::move(loop);
    wake = !wakePending_;
    wakePending_ = true;
  }
  if (wake) wake_();
}

HandReport HandWorker::take() {
  std::lock_guard lock(mutex_);
  HandReport out = std::move(report_);
  report_ = HandReport{};
  wakePending_ = false;
  return out;
}

}  // namespace ballcloth::gui
