// Runs a plan (run_plan.h) on any Hand and records it (docs/architecture.md section 4):
//
//   1. positioning: torque on, fixed target u(0); waits until both fingertips are within
//      positionToleranceMm of it (or positionTimeoutS passes), so the run starts from rest;
//   2. running: the plan's input as the hand's TargetFunction; plan time t = hand time - the hand
//      time at which the hand first evaluated it. Every IMU sample from then on becomes a row:
//      reference Xcr(t), dead-reckoned Xce (RunEvaluator), written to the session folder as it
//      comes (t_s is plan time, so the first row is within one IMU period of 0);
//      With a feedback loop (feedback_loop.h, options.feedback), the loop's input replaces the
//      plan's and its reference is the one scored; each completed cycle goes to the loop, which
//      changes the input from a later cycle boundary on;
//   3. finished durationS after the first row: the hand holds the last command, the session is
//      closed with the summary.
//
// The rows go to the disk on the recorder's own thread (session_recorder.h): poll() only queues
// them, so a slow disk never stalls the caller. A write error fails the run on the next poll()
// ("recording: ..."), and finishing waits for the last rows and session.json.
//
// Non-blocking use (the GUI, from a Qt timer): start(), then poll() as often as you like; poll()
// drains the hand and returns the new rows. Blocking use (the CLI): runFor(). Not thread-safe: call
// it from one thread; the hand does its own threading.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "device/hand/hand.h"
#include "device/recording/imu_correction.h"
#include "device/recording/session_reader.h"
#include "device/recording/session_recorder.h"
#include "device/run/feedback_loop.h"
#include "device/run/feedback_options.h"
#include "device/run/hand_record.h"
#include "device/run/identified_model.h"
#include "device/run/run_evaluator.h"
#include "device/run/run_failure.h"
#include "device/run/run_plan.h"
#include "device/run/run_summary_record.h"
#include "device/run/truth_figures.h"
#include "model/linear_map.h"
#include "model/params.h"

namespace ballcloth::device {

struct RunOptions {
  model::Params params;
  RunPlan plan;
  double durationS = 10.0;
  double zLimitMm = 20.0;               // the planner's travel check (the hand clamps anyway)
  std::optional<model::LinearMap> map;  // a fit the caller already has; else fitted at start()
  // A model identified from a recorded run: the plan is pre-compensated with it (its map replaces
  // `map`; run_plan.h), and feedback starts from it. Its gyro bias, when it has one, is taken off
  // every sample's gyro before anything reads it, and the session records the one correction that
  // does both the hand's and this (ImuCorrection, with the raw readings beside); an excitation
  // plan takes neither, being what identification measures.
  std::optional<IdentifiedModel> identified;
  std::filesystem::path recordParent;  // sessions go to recordParent/<timestamp>; empty: none
  HandRecord hand;                     // the hand's ports and calibration, for session.json
  double positionToleranceMm = 0.2;
  double positionTimeoutS = 5.0;  // hand time allowed for positioning
  double stallTimeoutS = 2.0;     // runFor(): wall time without samples before it fails
  FeedbackOptions feedback;       // off by default: open loop
  // The contact estimate the tracking figures use (docs/model.md section 5.7).
  ContactEstimate trackBy = ContactEstimate::kFused;
};

enum class RunState { kIdle, kPositioning, kRunning, kFinished, kFailed };

class RunController {
 public:
  // The hand must outlive the controller and be connected before start().
  RunController(Hand& hand, RunOptions options);
  ~RunController();  // stops (holds the hand, closes the session)

  // Fits the map if needed, resolves the plan, opens the session, starts positioning. Returns an
  // error message (state kFailed), empty on success.
  std::string start();
  // Drains the hand; returns the rows added since the last call, each with the simulated plant's
  // truth where the hand has one. The evaluator and the feedback loop see only the bench's part of
  // each row (BenchRow); the truth goes to the recorder, to the caller and to truthFigures().
  std::vector<SessionRow> poll();
  // Ends the run early (same as reaching durationS).
  void stop();
  // Blocking: start() if idle, poll until finished or failed. Returns the summary; on failure
  // error() says why. cancelled, when given, is asked between polls; true ends the run early as
  // stop() does.
  RunSummary runFor(const std::function<bool()>& cancelled = {});

  RunState state() const { return state_; }
  bool done() const { return state_ == RunState::kFinished || state_ == RunState::kFailed; }
  const std::string& error() const { return error_; }
  // The same failure as data, for a front end to word (kNone while not failed).
  const RunFailure& failure() const { return failure_; }
  RunSummary summary() const;
  const ResolvedPlan& plan() const { return resolved_; }
  const model::LinearMap& map() const { return map_; }
  std::filesystem::path sessionDir() const { return recorder_.dir(); }
  // The run's feedback loop, null for an open-loop run (or before start()).
  const FeedbackLoop* feedback() const { return feedback_.get(); }
  // The figures of the cycles completed so far; null before start().
  const CycleFigures* cycles() const { return evaluator_ ? &evaluator_->cycles() : nullptr; }

 private:
  void fail(const std::string& message, RunFailure why);
  void finish();
  void beginRunning(bool hasTruth);

  Hand& hand_;
  RunOptions options_;
  RunState state_ = RunState::kIdle;
  std::string error_;
  RunFailure failure_;
  std::string torqueOffCause_;  // HandStatus::torqueOffCause when the torque went off mid-run
  model::LinearMap map_;
  ResolvedPlan resolved_;
  std::unique_ptr<RunEvaluator> evaluator_;
  std::unique_ptr<FeedbackLoop> feedback_;
  std::unique_ptr<TruthFigures> truth_;  // judges by the plant's truth; never read back
  Eigen::Vector2d startInputMm_{0, 0};   // u(0): where positioning takes the fingertips
  SessionRecorder recorder_;
  std::vector<Sample> buffer_;
  std::vector<std::optional<PlantTruth>> truthBuffer_;
  std::shared_ptr<std::atomic<double>> planStart_;  // hand time of t = 0; NaN until it starts
  double firstRowS_ = -1.0;
  double positioningSinceS_ = -1.0;
  long droppedAtStart_ = 0;
  long finalDropped_ = 0;
  Eigen::Vector2d lastCommandMm_{0, 0};
  // The identified gyro bias folded into the hand's correction (imu_correction.h), applied to
  // every sample of the run; empty: the samples are taken as the hand gives them.
  std::optional<ImuCorrection> identifiedCorrection_;
};

// The summary of a recorded session, computed from its rows as the live run computed it.
// Throws std::invalid_argument when session.json lacks the plan or the parameters.
RunSummary summarizeSession(const RecordedSession& session);

}  // namespace ballcloth::device
