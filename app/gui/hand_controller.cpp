#include "app/gui/hand_controller.h"

#include "widgets/common/device_text.h"
#include "widgets/common/model_text.h"

namespace ballcloth::gui {

HandController::HandController(QObject* parent)
    : QObject(parent),
      connectJob_(
          [](const device::HandOptions& options, widgets::TaskProgress&) {
            Connection c;
            device::HandCreation created = device::createHand(options);
            if (!created.hand) {
              c.failure = std::move(created.failure);
              return c;
            }
            c.failure = created.hand->connect();
            if (c.failure.ok()) c.hand = std::move(created.hand);
            return c;
          },
          [this](const device::HandOptions& options, Connection c) {
            onConnected(options, std::move(c));
          }) {
  timer_.setTimerType(Qt::PreciseTimer);
  timer_.setInterval(kDefaultPollMs);
  connect(&timer_, &QTimer::timeout, this, &HandController::poll);
}

HandController::~HandController() {
  run_.reset();  // holds the hand and closes the session while the hand still exists
  if (hand_) hand_->disconnect();
}

void HandController::connectHand(const device::HandOptions& options) {
  disconnectHand();
  connecting_ = true;
  connectJob_.request(options);
}

void HandController::onConnected(const device::HandOptions& options, Connection c) {
  connecting_ = false;
  if (!c.hand) {
    emit connectFailed(widgets::DeviceText::connectFailure(c.failure));
    return;
  }
  hand_ = std::move(c.hand);
  handOptions_ = options;
  replayGeneration_ = -1;
  status_ = hand_->status();
  timer_.start();
  // The GUI's own words for the hand (translated), not the hand's English describe().
  const device::Playback* playback = hand_->playback();
  emit connected(widgets::DeviceText::handDescription(
      handOptions_, playback ? std::optional<long>(playback->sampleCount()) : std::nullopt));
  emit statusChanged(status_);
}

void HandController::disconnectHand() {
  connectJob_.discard();  // a connect under way is for a hand nobody wants any more
  connecting_ = false;
  if (!hand_) return;
  if (run_) finishRun();
  run_.reset();
  timer_.stop();
  hand_->disconnect();
  hand_.reset();
  status_ = device::HandStatus{};
  emit disconnected();
  emit statusChanged(status_);
}

bool HandController::remakeForGeometry(const model::Params& p) {
  // The factory's options, not the hand, say what was made: this is the factory's caller.
  if (!hand_ || isRunning() || handOptions_.kind != device::HandKind::kSimulated) return false;
  device::HandOptions options = handOptions_;
  options.params = p;
  options.simulated.params = p;
  connectHand(options);
  return true;
}

void HandController::setManualTargets(const Eigen::Vector2d& zMm) {
  if (!hand_ || isRunning() || playback()) return;
  hand_->setTargets(zMm);
}

QString HandController::startRun(const device::RunOptions& options) {
  if (!hand_) return tr("Connect a hand first.");
  if (playback()) return tr("A replay cannot run a plan; connect a hand.");
  if (isRunning()) return tr("A run is already going.");
  run_.reset();
  run_ = std::make_unique<device::RunController>(*hand_, options);
  const std::string error = run_->start();
  if (!error.empty()) {
    // The failure comes as data too (a spin beyond the travel among it): word it in the UI's
    // language.
    const QString text = widgets::DeviceText::runFailure(run_->failure());
    run_.reset();
    return text.isEmpty() ? QString::fromStdString(error) : text;
  }
  recordingReported_ = false;
  emit runStarted(QString::fromStdString(run_->sessionDir().string()));
  return {};
}

void HandController::stopRun() {
  if (!isRunning()) return;
  run_->stop();
  finishRun();  // reports the end at once: poll() polls only a run that is still going
}

void HandController::finishRun() {
  const bool failed = run_->state() == device::RunState::kFailed;
  emit runEnded(failed, failed ? widgets::DeviceText::runFailure(run_->failure()) : QString(),
                QString::fromStdString(run_->sessionDir().string()));
}

void HandController::emergencyStop() {
  if (!hand_) return;
  hand_->emergencyStop();  // first: torque off before anything else happens
  if (isRunning()) {
    run_->stop();
    finishRun();
  }
  poll();
}

void HandController::clearEmergencyStop() {
  if (!hand_) return;
  hand_->clearEmergencyStop();
  poll();
}

void HandController::setTorque(bool on) {
  if (!hand_) return;
  hand_->setTorque(on);
  poll();
}

void HandController::poll() {
  if (!hand_) return;
  if (device::Playback* p = playback()) {
    pollPlayback(*p);
  } else if (run_ && !run_->done()) {
    std::vector<device::SessionRow> rows = run_->poll();
    if (!rows.empty()) emit rowsArrived(rows, true);
    if (!recordingReported_ && !run_->sessionDir().empty()) {
      recordingReported_ = true;
      emit recordingStarted(QString::fromStdString(run_->sessionDir().string()));
    }
    if (run_->done()) finishRun();
  } else {
    samples_.clear();
    truth_.clear();
    hand_->takeSamplesWithTruth(samples_, truth_);
    if (!samples_.empty()) {
      rows_.clear();
      rows_.reserve(samples_.size());
      for (std::size_t i = 0; i < samples_.size(); ++i) {
        device::BenchRow bench;
        bench.sample = samples_[i];
        rows_.emplace_back(std::move(bench), std::move(truth_[i]));
      }
      emit rowsArrived(rows_, false);
    }
  }
  status_ = hand_->status();
  emit statusChanged(status_);
}

void HandController::pollPlayback(device::Playback& playback) {
  const long generation = playback.generation();
  rows_.clear();
  playback.takeRows(rows_);  // the recorded rows, with the Xcr and Xce of the recording
  if (generation != replayGeneration_ || playback.generation() != generation) {
    replayGeneration_ = playback.generation();
    emit replayRestarted();
  }
  if (!rows_.empty()) emit rowsArrived(rows_, true);
}

}  // namespace ballcloth::gui
