// The GUI's device thread. It owns the Hand and the RunController of the current run and makes
// every call that may wait (docs/architecture.md section 3.1; device/hand/hand.h says which):
// creating and connecting a hand, disconnecting it, torque on and off, the reset of an emergency
// stop, a run's start (its plan, torque-on and the positioning target) and its end (the
// recorder's close, which joins the writer and fsyncs), in the order the UI thread asked for them,
// and polls the hand every pollMs in between: the run's rows (and with them the recorder's open
// and writes), or the samples outside a run, or a replay's rows. The emergency stop does not
// queue here: it has its own lane (emergency_stop_lane.h), whose hand this thread sets.
//
// What the thread finds goes into a mailbox, in order (HandReport): events, the newest status and
// the feedback loop's status. The first entry after a take() calls wake(), from the worker
// thread; the owner then take()s on its own thread. Rows that arrive while the owner is slow join
// the events already waiting, so a starved UI thread meets one batch, not a backlog of calls.
//
// Not a QObject and free of Qt: HandController (the UI side) marshals wake() onto the UI thread.
// The public calls are for the owner's thread only; each returns at once.
#pragma once

#include <chrono>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "device/hand/hand.h"
#include "device/hand/hand_factory.h"
#include "device/run/run_controller.h"

namespace ballcloth::gui {

class EmergencyStopLane;

namespace hand_event {

// generation: the connect request this hand answers (HandWorker::connect()).
struct Connected {
  long generation = 0;
  device::Hand* hand = nullptr;  // owned by the worker until the owner asks for a disconnect
  device::HandOptions options;
};
struct ConnectFailed {
  long generation = 0;
  device::ConnectFailure failure;
};
// A hand was dropped (generation 0: there was none). requested: the answer to disconnect().
struct Disconnected {
  long generation = 0;
  bool requested = false;
};
// setTorque() and clearEmergencyStop() have returned.
struct TorqueSet {
  bool on = false;
};
struct StopCleared {};
// hasReference: the rows carry a reference and an estimate (a run or a replay).
struct Rows {
  std::vector<device::SessionRow> rows;
  bool hasReference = false;
};
// A replay seek or restart: what was shown before no longer follows.
struct ReplayRestarted {};
// The run has started positioning with this plan.
struct RunStarted {
  device::ResolvedPlan plan;
};
struct RunStartFailed {
  device::RunFailure failure;
  std::string error;  // English, for a failure the codes do not cover
};
struct RecordingStarted {
  std::filesystem::path dir;
};
struct RunEnded {
  bool failed = false;
  device::RunFailure failure;
  std::string error;
  std::filesystem::path dir;
  device::SessionSummary summary;  // the figures the run ended with
};

}  // namespace hand_event

using HandEvent =
    std::variant<hand_event::Connected, hand_event::ConnectFailed, hand_event::Disconnected,
                 hand_event::TorqueSet, hand_event::StopCleared, hand_event::Rows,
                 hand_event::ReplayRestarted, hand_event::RunStarted, hand_event::RunStartFailed,
                 hand_event::RecordingStarted, hand_event::RunEnded>;

struct HandReport {
  std::vector<HandEvent> events;                  // oldest first
  std::optional<device::HandStatus> status;       // the newest, when a hand was polled
  std::optional<device::SessionController> loop;  // the run's feedback loop, when it has one
};

class HandWorker {
 public:
  static constexpr std::chrono::milliseconds kDefaultPoll{20};

  // lane: the emergency stop lane, which must outlive the worker; wake: see above.
  HandWorker(EmergencyStopLane& lane, std::function<void()> wake,
             std::chrono::milliseconds poll = kDefaultPoll);
  // Ends a run (closing its session), disconnects the hand and joins the thread: this waits.
  ~HandWorker();
  HandWorker(const HandWorker&) = delete;
  HandWorker& operator=(const HandWorker&) = delete;

  // Creates and connects a hand, unless a newer connect was asked for (supersede()) by the time it
  // would start; a hand whose connect ends after that is dropped unseen (disconnected).
  void connect(long generation, device::HandOptions options);
  // Connects older than generation are no longer wanted.
  void supersede(long generation);
  // Ends a run and disconnects the hand; Disconnected (requested) follows.
  void disconnect();
  // TorqueSet follows, then the status.
  void setTorque(bool on);
  // StopCleared follows, then the status.
  void clearEmergencyStop();
  // RunStarted or RunStartFailed follows.
  void startRun(device::RunOptions options);
  // RunEnded follows when a run was going.
  void stopRun();

  // Everything reported since the last take().
  HandReport take();

 private:
  void post(std::function<void()> task);
  void loop();
  void pollHand();
  void pollPlayback(device::Playback& playback);
  void finishRun();
  // Ends a run and disconnects the hand; returns its generation, 0 when there was none.
  long dropHand();
  void report(HandEvent event);
  void reportRows(std::vector<device::SessionRow> rows, bool hasReference);
  void reportStatus();

  EmergencyStopLane& lane_;
  std::function<void()> wake_;
  const std::chrono::milliseconds poll_;

  // Worker thread only.
  std::unique_ptr<device::Hand> hand_;
  long handGeneration_ = 0;
  std::unique_ptr<device::RunController> run_;
  bool recordingReported_ = false;
  long replayGeneration_ = -1;
  std::vector<device::Sample> samples_;
  std::vector<std::optional<device::PlantTruth>> truth_;

  // Guarded by mutex_.
  std::mutex mutex_;
  std::condition_variable wakeWorker_;
  std::deque<std::function<void()>> tasks_;
  bool quit_ = false;
  long latestConnect_ = 0;
  HandReport report_;
  bool wakePending_ = false;  // wake() called and no take() since

  std::thread thread_;  // last: starts once everything above exists
};

}  // namespace ballcloth::gui
