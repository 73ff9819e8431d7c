#include "app/gui/hand_binding.h"

#include <QAction>
#include <QDockWidget>
#include <QLabel>

#include "app/gui/control_dock.h"
#include "app/gui/hand_controller.h"
#include "app/gui/link_status.h"
#include "app/gui/run_launcher.h"
#include "widgets/common/device_text.h"
#include "widgets/common/run_summary_text.h"
#include "widgets/panels/connection_panel.h"
#include "widgets/panels/manual_panel.h"
#include "widgets/panels/replay_timeline.h"
#include "widgets/panels/run_control.h"
#include "widgets/panels/spin_panel.h"

namespace ballcloth::gui {

HandBinding::HandBinding(HandController& controller, RunLauncher& launcher, Parts parts,
                         QObject* parent)
    : QObject(parent), controller_(controller), launcher_(launcher), parts_(parts) {
  widgets::RunControl* run = parts_.dock->runControl();
  connect(run, &widgets::RunControl::startRequested, this, &HandBinding::requestStart);
  connect(run, &widgets::RunControl::stopRequested, &controller_, &HandController::stopRun);
  connect(run, &widgets::RunControl::emergencyStopRequested, &controller_,
          &HandController::emergencyStop);
  connect(run, &widgets::RunControl::clearEmergencyStopRequested, &controller_,
          &HandController::clearEmergencyStop);
  connect(run, &widgets::RunControl::torqueRequested, &controller_, &HandController::setTorque);

  connect(&controller_, &HandController::connected, this, &HandBinding::onConnected);
  connect(&controller_, &HandController::connectFailed, this, [this](const QString& error) {
    parts_.dock->connection()->setConnected(false, QString());
    parts_.message->setText(tr("Could not connect: %1").arg(error));
  });
  connect(&controller_, &HandController::disconnected, this, [this] {
    parts_.dock->connection()->setConnected(false, QString());
    parts_.timelineDock->hide();
    parts_.dock->manual()->setEnabled(true);
  });
  connect(&controller_, &HandController::statusChanged, this, &HandBinding::onStatus);
  connect(&controller_, &HandController::requestsChanged, this, &HandBinding::updateRunControl);
  connect(&controller_, &HandController::runStarted, this, [this] {
    parts_.dock->spin()->showLoopStatus(std::nullopt);
    parts_.dock->showRunSummary(QString());
    parts_.link->setRecording(false, QString());
    parts_.message->setText(tr("Running"));
  });
  // The spin-rate loop's C, f and efficiency as they adapt, shown by the Spin panel.
  connect(&controller_, &HandController::rowsArrived, this, [this] {
    const HandController::RunInfo* run = controller_.run();
    if (run != nullptr && run->loop && controller_.isRunning()) {
      parts_.dock->spin()->showLoopStatus(run->loop);
    }
  });
  connect(&controller_, &HandController::recordingStarted, this, [this](const QString& dir) {
    parts_.link->setRecording(true, dir);
    parts_.message->setText(tr("Running, recording to %1").arg(dir));
  });
  connect(&controller_, &HandController::runEnded, this,
          [this](bool failed, const QString& error, const QString& dir) {
            parts_.link->setRecording(false, dir);
            parts_.message->setText(failed ? tr("Run failed: %1").arg(error)
                                           : tr("Run finished; recorded in %1").arg(dir));
            // The figures ballcloth-cli run --json reports, for the run that just ended.
            const HandController::RunInfo* run = controller_.run();
            if (run != nullptr && run->summary && !failed) {
              parts_.dock->showRunSummary(
                  widgets::RunSummaryText::describe(*run->summary, run->plan.plan));
            }
          });
}

void HandBinding::onConnected(const QString& description) {
  parts_.dock->connection()->setConnected(true, description);
  parts_.message->setText(tr("Connected: %1").arg(description));
  device::Playback* playback = controller_.playback();
  parts_.timelineDock->setVisible(playback != nullptr);
  parts_.dock->manual()->setEnabled(playback == nullptr);
  // A replayed session shows the figures its run ended with, as a run that just ended does.
  const device::SessionManifest* recorded = playback ? &playback->manifest() : nullptr;
  parts_.dock->showRunSummary(
      recorded && recorded->summary && recorded->plan && recorded->summary->error.empty()
          ? widgets::RunSummaryText::describe(*recorded->summary, recorded->plan->plan)
          : QString());
  if (playback != nullptr) {
    parts_.timeline->setDurationS(playback->durationS());
    parts_.timeline->setTimeS(0.0);
  } else {
    controller_.setManualTargets(parts_.dock->manual()->input());
  }
  launcher_.tryStart();
}

void HandBinding::onStatus() {
  const device::HandStatus& s = controller_.status();
  parts_.link->setStatus(s, controller_.isConnected());
  updateRunControl();
  const QString message = widgets::DeviceText::handMessage(s.message);
  if (!message.isEmpty() && message != lastHandMessage_) parts_.message->setText(message);
  lastHandMessage_ = message;
}

void HandBinding::requestStart() {
  if (parts_.dock->mode() == RunMode::kManual) {
    parts_.message->setText(tr("Choose Spin or Orbit to start a run; Manual follows the sliders."));
    return;
  }
  launcher_.request(parts_.dock->mode());
  if (launcher_.pending()) {
    parts_.message->setText(tr("Starting as soon as the hand and the fit are ready…"));
  }
}

void HandBinding::updateRunControl() {
  const device::HandStatus& s = controller_.status();
  const bool replay = controller_.playback() != nullptr;
  const bool live = controller_.isConnected() && !replay;
  widgets::RunControl::State state;
  state.connected = live;
  state.replay = replay;
  state.running = controller_.isRunning();
  state.runStopping = controller_.runPhase() == HandController::RunPhase::kStopping;
  state.torqueOn = s.torqueOn;
  state.emergencyStopped = s.emergencyStopped;
  state.stopPending = controller_.stopPending();
  state.torqueRequested = controller_.torquePending();
  // In manual mode Start explains that it needs Spin or Orbit; the torque state shows in every
  // mode.
  parts_.dock->runControl()->setState(state);
  parts_.actions->start->setEnabled(live && !state.running);
  parts_.actions->stop->setEnabled(state.running && !state.runStopping);
  parts_.actions->playPause->setEnabled(replay);
}

}  // namespace ballcloth::gui
