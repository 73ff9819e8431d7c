#include "app/gui/hand_controller.h"

#include <utility>

#include "widgets/common/device_text.h"

namespace ballcloth::gui {

HandController::HandController(QObject* parent)
    : QObject(parent),
      lane_([this](std::optional<device::HandStatus> status) {
        // The lane's thread: hand the answer to the UI thread, which may be busy.
        QMetaObject::invokeMethod(
            this,
            [this, status = std::move(status)] {
              if (!status) {
                stopPending_ = false;  // there was no hand to stop
                emit requestsChanged();
              } else if (hand_ != nullptr) {
                takeStatus(*status);
              }
            },
            Qt::QueuedConnection);
      }),
      worker_(lane_, [this] {
        QMetaObject::invokeMethod(
            this, [this] { drain(); }, Qt::QueuedConnection);
      }) {}

HandController::~HandController() = default;

void HandController::connectHand(const device::HandOptions& options) {
  disconnectHand();
  connecting_ = true;
  worker_.connect(++generation_, options);
  emit requestsChanged();
}

void HandController::disconnectHand() {
  // A connect under way is for a hand nobody wants any more: the worker drops it.
  worker_.supersede(++generation_);
  connecting_ = false;
  hand_ = nullptr;
  if (runPhase_ != RunPhase::kNone) runPhase_ = RunPhase::kStopping;
  ++disconnecting_;
  worker_.disconnect();
  emit requestsChanged();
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
  hand_->setTargets(zMm);  // never blocks (hand.h)
}

QString HandController::startRun(const device::RunOptions& options) {
  if (!hand_) return tr("Connect a hand first.");
  if (playback()) return tr("A replay cannot run a plan; connect a hand.");
  if (isRunning()) return tr("A run is already going.");
  runPhase_ = RunPhase::kStarting;
  run_.reset();
  worker_.startRun(options);
  emit requestsChanged();
  return {};
}

void HandController::stopRun() {
  if (runPhase_ != RunPhase::kStarting && runPhase_ != RunPhase::kRunning) return;
  runPhase_ = RunPhase::kStopping;
  worker_.stopRun();  // a start still queued runs first and is stopped at once
  emit requestsChanged();
}

void HandController::emergencyStop() {
  lane_.trigger();  // first: the torque goes off before anything else happens
  stopPending_ = true;
  if (runPhase_ == RunPhase::kStarting || runPhase_ == RunPhase::kRunning) {
    runPhase_ = RunPhase::kStopping;
    worker_.stopRun();
  }
  emit requestsChanged();
}

void HandController::clearEmergencyStop() {
  if (!hand_) return;
  worker_.clearEmergencyStop();
}

void HandController::setTorque(bool on) {
  if (!hand_) return;
  torquePending_ = on;
  worker_.setTorque(on);
  emit requestsChanged();
}

void HandController::takeStatus(const device::HandStatus& status) {
  status_ = status;
  // The servos have confirmed the stop (or the hand was stopped already).
  if (stopPending_ && status.emergencyStopped && !status.torqueOn) {
    stopPending_ = false;
    emit requestsChanged();
  }
  emit statusChanged(status_);
}

void HandController::drain() {
  HandReport report = worker_.take();
  for (HandEvent& event : report.events) {
    std::visit([this](auto& e) { handle(e); }, event);
  }
  if (report.loop && run_ && runPhase_ != RunPhase::kNone) run_->loop = std::move(report.loop);
  if (report.status && hand_ != nullptr) takeStatus(*report.status);
}

void HandController::handle(hand_event::Connected& e) {
  if (e.generation != generation_) return;  // superseded: the worker drops it on a later request
  connecting_ = false;
  hand_ = e.hand;
  handGeneration_ = e.generation;
  handOptions_ = std::move(e.options);
  status_ = hand_->status();
  // The GUI's own words for the hand (translated), not the hand's English describe().
  const device::Playback* playback = hand_->playback();
  emit connected(widgets::DeviceText::handDescription(
      handOptions_, playback ? std::optional<long>(playback->sampleCount()) : std::nullopt));
  emit requestsChanged();
  emit statusChanged(status_);
}

void HandController::handle(hand_event::ConnectFailed& e) {
  if (e.generation != generation_) return;
  connecting_ = false;
  emit connectFailed(widgets::DeviceText::connectFailure(e.failure));
  emit requestsChanged();
}

void HandController::handle(hand_event::Disconnected& e) {
  if (e.requested && disconnecting_ > 0) --disconnecting_;
  if (e.generation != 0 && e.generation == handGeneration_) {
    handGeneration_ = 0;
    status_ = device::HandStatus{};
    stopPending_ = false;
    torquePending_.reset();
    emit disconnected();
    emit statusChanged(status_);
  }
  emit requestsChanged();
}

void HandController::handle(hand_event::TorqueSet&) {
  torquePending_.reset();
  emit requestsChanged();
}

void HandController::handle(hand_event::StopCleared&) { emit requestsChanged(); }

void HandController::handle(hand_event::Rows& e) {
  if (hand_ != nullptr) emit rowsArrived(e.rows, e.hasReference);
}

void HandController::handle(hand_event::ReplayRestarted&) {
  if (hand_ != nullptr) emit replayRestarted();
}

void HandController::handle(hand_event::RunStarted& e) {
  run_ = RunInfo{std::move(e.plan), {}, std::nullopt, std::nullopt, false};
  // A stop asked for while it started is already on its way.
  if (runPhase_ == RunPhase::kStarting) runPhase_ = RunPhase::kRunning;
  emit runStarted(QString());
  emit requestsChanged();
}

void HandController::handle(hand_event::RunStartFailed& e) {
  runPhase_ = RunPhase::kNone;
  run_.reset();
  // The failure comes as data too (a spin beyond the travel among it): word it in the UI's
  // language.
  const QString text = widgets::DeviceText::runFailure(e.failure);
  emit startFailed(text.isEmpty() ? QString::fromStdString(e.error) : text);
  emit requestsChanged();
}

void HandController::handle(hand_event::RecordingStarted& e) {
  if (run_) run_->sessionDir = e.dir;
  emit recordingStarted(QString::fromStdString(e.dir.string()));
}

void HandController::handle(hand_event::RunEnded& e) {
  runPhase_ = RunPhase::kNone;
  if (run_) {
    run_->summary = std::move(e.summary);
    run_->failed = e.failed;
    if (run_->sessionDir.empty()) run_->sessionDir = e.dir;
  }
  emit runEnded(e.failed, e.failed ? widgets::DeviceText::runFailure(e.failure) : QString(),
                QString::fromStdString(e.dir.string()));
  emit requestsChanged();
}

}  // namespace ballcloth::gui
