// The app's one owner of the hand, as the UI thread sees it. The hand itself (serial, simulated or
// replay; it does not care which) and the RunController of the current run live on the device
// thread (HandWorker), which makes every call that may wait; the emergency stop has a lane of its
// own (EmergencyStopLane). Nothing here waits: each request is handed on and returns, and what
// the device thread reports arrives as signals, in the order it happened, whenever the UI thread
// is free to take it.
//
// Requests and what follows them:
//   connectHand()    connected() or connectFailed(); the newest request wins: a connect asked for
//                    while another runs waits for it, and the older hand is dropped unseen
//   disconnectHand() disconnected() once the hand's threads are joined (isConnected() is false at
//                    once: nothing more is asked of it)
//   startRun()       runStarted() or, for a run that could not start, startFailed()
//   stopRun()        runEnded() once the session is closed
//   emergencyStop()  the stop reaches the hand at once; stopPending() until the hand confirms the
//                    torque is off (statusChanged()), and the run ends (runEnded())
//   setTorque(), clearEmergencyStop()  statusChanged() when the hand has done it
//
// What comes out besides: rowsArrived() with every sample as a session row (reference Xcr and
// dead-reckoned Xce filled in during a run or a replay, NaN-free zeros otherwise: see
// hasReference) and statusChanged() with the link health.
#pragma once

#include <QObject>
#include <QString>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "app/gui/emergency_stop_lane.h"
#include "app/gui/hand_worker.h"
#include "device/hand/hand.h"
#include "device/hand/hand_factory.h"
#include "device/hand/playback.h"
#include "device/run/run_controller.h"

namespace ballcloth::gui {

class HandController : public QObject {
  Q_OBJECT

 public:
  // Where the current (or last) run is, as far as the UI thread knows.
  enum class RunPhase {
    kNone,      // no run
    kStarting,  // asked for; the device thread plans it and turns the torque on
    kRunning,   // positioning or running
    kStopping,  // a stop (or an emergency stop) asked for; the session is being closed
  };

  // What the UI thread knows of the current or the last run.
  struct RunInfo {
    device::ResolvedPlan plan;
    std::filesystem::path sessionDir;               // empty until the recording opens
    std::optional<device::SessionController> loop;  // the feedback loop's newest status
    std::optional<device::SessionSummary> summary;  // once it has ended
    bool failed = false;
  };

  explicit HandController(QObject* parent = nullptr);
  // Ends a run, disconnects the hand and joins the device thread: this waits, so a window
  // disconnects first (and waits for disconnected()) before it goes.
  ~HandController() override;

  void connectHand(const device::HandOptions& options);
  void disconnectHand();
  bool isConnected() const { return hand_ != nullptr; }
  bool isConnecting() const { return connecting_; }
  // A disconnect asked for and not yet done.
  bool isDisconnecting() const { return disconnecting_ > 0; }
  // The connected hand, for the calls hand.h marks as never waiting (targets, status, playback,
  // describe). Null while none is connected; it stays valid until disconnectHand() or the next
  // connectHand().
  device::Hand* hand() const { return hand_; }
  // The options the connected hand was made from (valid while isConnected()).
  const device::HandOptions& handOptions() const { return handOptions_; }
  // A new bench geometry. A simulated hand models it, so unless it runs it is made again from its
  // own options with p (returns true: connected() follows); a serial hand and a replay keep
  // theirs.
  bool remakeForGeometry(const model::Params& p);
  // The hand's timeline; null unless it plays a recorded session.
  device::Playback* playback() const { return hand_ ? hand_->playback() : nullptr; }

  // Manual mode: fixed fingertip targets (ignored during a run and by a replay).
  void setManualTargets(const Eigen::Vector2d& zMm);

  // Asks the device thread to start a run on the connected hand. options.map should hold the fit
  // (else the run fits on the device thread). Returns why it cannot even be asked for (no hand, a
  // replay, a run going), empty when it was.
  QString startRun(const device::RunOptions& options);
  void stopRun();
  // A run asked for, going or stopping.
  bool isRunning() const { return runPhase_ != RunPhase::kNone; }
  RunPhase runPhase() const { return runPhase_; }
  // The current run, or the last one after it ended; null before the first.
  const RunInfo* run() const { return run_ ? &*run_ : nullptr; }

  void emergencyStop();
  // An emergency stop was asked for and the hand has not yet said that its torque is off.
  bool stopPending() const { return stopPending_; }
  void clearEmergencyStop();
  void setTorque(bool on);
  // A torque request is with the device thread: the torque it asked for (until status() shows it).
  std::optional<bool> torquePending() const { return torquePending_; }
  const device::HandStatus& status() const { return status_; }

 signals:
  void connected(const QString& description);
  void connectFailed(const QString& error);
  void disconnected();
  // hasReference: the rows carry a reference and an estimate (run or replay).
  void rowsArrived(const std::vector<ballcloth::device::SessionRow>& rows, bool hasReference);
  void statusChanged(const ballcloth::device::HandStatus& status);
  void runStarted(const QString& sessionDir);
  void startFailed(const QString& error);
  void runEnded(bool failed, const QString& error, const QString& sessionDir);
  // The run's session folder once it is open (the run opens it when positioning ends).
  void recordingStarted(const QString& sessionDir);
  // A replay seek or restart: views should drop what they show and follow from here.
  void replayRestarted();
  // A request's state changed (runPhase(), stopPending(), torquePending(), isDisconnecting()).
  void requestsChanged();

 private:
  void drain();
  void handle(hand_event::Connected& e);
  void handle(hand_event::ConnectFailed& e);
  void handle(hand_event::Disconnected& e);
  void handle(hand_event::TorqueSet& e);
  void handle(hand_event::StopCleared& e);
  void handle(hand_event::Rows& e);
  void handle(hand_event::ReplayRestarted& e);
  void handle(hand_event::RunStarted& e);
  void handle(hand_event::RunStartFailed& e);
  void handle(hand_event::RecordingStarted& e);
  void handle(hand_event::RunEnded& e);
  void takeStatus(const device::HandStatus& status);

  device::Hand* hand_ = nullptr;  // owned by the worker
  long handGeneration_ = 0;
  device::HandOptions handOptions_;
  long generation_ = 0;  // of the newest connect request
  bool connecting_ = false;
  int disconnecting_ = 0;  // disconnects asked for and not yet answered
  RunPhase runPhase_ = RunPhase::kNone;
  std::optional<RunInfo> run_;
  bool stopPending_ = false;
  std::optional<bool> torquePending_;
  device::HandStatus status_;
  // Declared last, in this order: the worker (which sets the lane's hand) dies before the lane, and
  // both before the state their reports are drained into.
  EmergencyStopLane lane_;
  HandWorker worker_;
};

}  // namespace ballcloth::gui
