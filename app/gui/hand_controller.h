// The app's one owner of the hand: it holds the std::unique_ptr<device::Hand> (serial, simulated or
// replay; it does not care which) and the device::RunController of the current run, and polls them
// from a QTimer on the UI thread. Polling only drains queues the hand's own threads fill, so it
// never blocks; creating and connecting a hand (opening ports, IMU baud detection, reading a
// recorded session) runs on a background thread, the newest request winning (LatestJob): a connect
// asked for while another is under way waits for it, and the older hand is dropped (and so
// disconnected) unseen.
//
// What comes out: rowsArrived() with every sample as a session row (reference Xcr and dead-reckoned
// Xce filled in during a run or a replay, NaN-free zeros otherwise: see hasReference) and
// statusChanged() with the link health.
#pragma once

#include <QObject>
#include <QString>
#include <QTimer>
#include <memory>
#include <optional>
#include <vector>

#include "device/hand/hand.h"
#include "device/hand/hand_factory.h"
#include "device/hand/playback.h"
#include "device/run/run_controller.h"
#include "widgets/common/latest_job.h"

namespace ballcloth::gui {

class HandController : public QObject {
  Q_OBJECT

 public:
  static constexpr int kDefaultPollMs = 20;

  explicit HandController(QObject* parent = nullptr);
  ~HandController() override;

  // Replaces the current hand: creates and connects the new one in the background, then emits
  // connected() or connectFailed().
  void connectHand(const device::HandOptions& options);
  void disconnectHand();
  bool isConnected() const { return hand_ != nullptr; }
  bool isConnecting() const { return connecting_; }
  device::Hand* hand() const { return hand_.get(); }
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

  // Starts a run on the connected hand. options.map should hold the fit (else the run fits on this
  // thread). Returns an error message, empty on success.
  QString startRun(const device::RunOptions& options);
  void stopRun();
  bool isRunning() const { return run_ && !run_->done(); }
  const device::RunController* run() const { return run_.get(); }

  void emergencyStop();
  void clearEmergencyStop();
  void setTorque(bool on);
  const device::HandStatus& status() const { return status_; }

  void setPollIntervalMs(int ms) { timer_.setInterval(ms); }
  // One poll now (the timer calls this); tests use it to avoid waiting for the timer.
  void poll();

 signals:
  void connected(const QString& description);
  void connectFailed(const QString& error);
  void disconnected();
  // hasReference: the rows carry a reference and an estimate (run or replay).
  void rowsArrived(const std::vector<ballcloth::device::SessionRow>& rows, bool hasReference);
  void statusChanged(const ballcloth::device::HandStatus& status);
  void runStarted(const QString& sessionDir);
  void runEnded(bool failed, const QString& error, const QString& sessionDir);
  // The run's session folder once it is open (the run opens it when positioning ends).
  void recordingStarted(const QString& sessionDir);
  // A replay seek or restart: views should drop what they show and follow from here.
  void replayRestarted();

 private:
  // What a connect job returns; a dropped one disconnects its hand as it is destroyed.
  struct Connection {
    std::unique_ptr<device::Hand> hand;
    device::ConnectFailure failure;
  };

  void onConnected(const device::HandOptions& options, Connection c);
  void pollPlayback(device::Playback& playback);
  void finishRun();

  std::unique_ptr<device::Hand> hand_;
  device::HandOptions handOptions_;
  std::unique_ptr<device::RunController> run_;
  QTimer timer_;
  bool connecting_ = false;
  long replayGeneration_ = -1;
  bool recordingReported_ = false;
  device::HandStatus status_;
  std::vector<device::Sample> samples_;
  std::vector<std::optional<device::PlantTruth>> truth_;
  std::vector<device::SessionRow> rows_;
  // Last: dies first, so a connect finishing during destruction reaches nothing.
  widgets::LatestJob<device::HandOptions, Connection> connectJob_;
};

}  // namespace ballcloth::gui
