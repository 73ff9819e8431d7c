#include "device/run/run_controller.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

namespace ballcloth::device {

namespace {

SessionParameters sessionParameters(const model::Params& p, const model::LinearMap& map,
                                    const RunOptions& o) {
  SessionParameters r;
  r.params = p;
  r.map = map;
  r.durationS = o.durationS;
  r.zLimitMm = o.zLimitMm;
  return r;
}

}  // namespace

RunController::RunController(Hand& hand, RunOptions options)
    : hand_(hand), options_(std::move(options)) {}

RunController::~RunController() { stop(); }

std::string RunController::start() {
  if (state_ != RunState::kIdle) {
    failure_ = {RunFailureCode::kAlreadyStarted};
    return "the run has already been started";
  }
  if (auto e = model::validate(options_.params)) {
    fail(*e, {RunFailureCode::kInvalidParams, 0, 0, 0, *e});
    return error_;
  }
  if (!std::isfinite(options_.durationS) || options_.durationS <= 0.0) {
    fail("the run duration must be positive, got " + std::to_string(options_.durationS) + " s",
         {RunFailureCode::kBadDuration, options_.durationS});
    return error_;
  }
  if (options_.identified) {
    map_ = options_.identified->map;
  } else if (options_.map) {
    map_ = *options_.map;
  } else {
    const model::LinearFit fit = model::fitLinearMap(options_.params);
    if (!fit.ok) {
      RunFailure why{RunFailureCode::kFitFailed};
      why.fit = fit;
      fail("fitting the linear map failed: " + fit.error, std::move(why));
      return error_;
    }
    map_ = fit.map;
  }
  resolved_ =
      options_.identified
          ? resolvePlan(options_.plan, *options_.identified, options_.params, options_.zLimitMm)
          : resolvePlan(options_.plan, map_, options_.params, options_.zLimitMm);
  if (!resolved_.ok) {
    RunFailure why{RunFailureCode::kNoPlan, 0, 0, 0, resolved_.error};
    why.travel = resolved_.travel;
    fail(resolved_.error, std::move(why));
    return error_;
  }
  if (options_.identified && options_.identified->gyroBiasDps &&
      options_.plan.kind != PlanKind::kExcite) {
    // The bias was measured on the readings this hand gives, corrected if it corrects them.
    identifiedCorrection_ = withBallFrameGyroBias(
        options_.hand.imuCorrection.value_or(ImuCorrection{}), *options_.identified->gyroBiasDps);
  }
  FeedbackLoopCreation loop =
      makeFeedbackLoop(options_.feedback, resolved_, map_, options_.params, options_.zLimitMm);
  if (!loop.error.empty()) {
    fail(loop.error, RunFailure{RunFailureCode::kNoPlan, 0, 0, 0, loop.error});
    return error_;
  }
  feedback_ = std::move(loop.loop);
  startInputMm_ = runInput(feedback_.get(), resolved_)(0.0);
  evaluator_ = std::make_unique<RunEvaluator>(options_.params, resolved_.periodS, options_.trackBy);
  truth_ = std::make_unique<TruthFigures>(resolved_.periodS);
  droppedAtStart_ = hand_.status().droppedFrames;
  // Samples from before the run say nothing about it (and would start the positioning clock early).
  buffer_.clear();
  hand_.takeSamples(buffer_);
  buffer_.clear();
  hand_.setTorque(true);
  hand_.setTargets(startInputMm_);
  lastCommandMm_ = startInputMm_;
  state_ = RunState::kPositioning;
  return {};
}

void RunController::beginRunning(bool hasTruth) {
  // The plan's clock starts when the hand first evaluates the function: a hand may be ahead of the
  // samples we have seen (a fast simulation) or behind (a serial bus), and either way the input
  // starts at u(0) without a jump. Samples from before that instant are not part of the run.
  planStart_ = std::make_shared<std::atomic<double>>(std::nan(""));
  // A feedback loop's input shares only the loop's thread-safe schedule with this thread; a plan's
  // input is a copy of the resolved plan. Both keep the plan's lag compensation.
  const PlanInput input = runInput(feedback_.get(), resolved_);
  hand_.setTargetFunction([input, start = planStart_](double tS) {
    double t0 = start->load();
    if (std::isnan(t0)) {
      start->store(tS);
      t0 = tS;
    }
    return input(tS - t0);
  });
  state_ = RunState::kRunning;
  if (options_.recordParent.empty()) return;
  SessionInfo info;
  info.parameters = sessionParameters(options_.params, map_, options_);
  SessionPlan plan;
  plan.plan = options_.plan;
  plan.periodS = resolved_.periodS;
  plan.referenceAmplitudeMm = resolved_.reference.amplitudeMm;
  plan.trackingEstimate = options_.trackBy;
  if (options_.feedback.learn) plan.learnFrom = options_.feedback.learnFrom;
  info.plan = plan;
  info.ports = options_.hand.ports;
  info.calibration = options_.hand.calibration;
  info.imuCorrection = identifiedCorrection_ ? identifiedCorrection_ : options_.hand.imuCorrection;
  info.hasTruth = hasTruth;
  info.hasCommand = feedback_ != nullptr;  // every row of a loop's run carries its command
  info.hasEstimates = true;                // every row carries the run's three estimates
  const std::string error = recorder_.open(newSessionDir(options_.recordParent), info);
  if (!error.empty()) fail("recording: " + error, {RunFailureCode::kRecording, 0, 0, 0, error});
}

std::vector<SessionRow> RunController::poll() {
  std::vector<SessionRow> rows;
  if (state_ != RunState::kPositioning && state_ != RunState::kRunning) return rows;
  buffer_.clear();
  truthBuffer_.clear();
  hand_.takeSamplesWithTruth(buffer_, truthBuffer_);
  for (std::size_t i = 0; i < buffer_.size(); ++i) {
    const Sample& s = buffer_[i];
    if (!s.hasImu) continue;
    if (state_ == RunState::kPositioning) {
      if (positioningSinceS_ < 0.0) positioningSinceS_ = s.tS;
      const Eigen::Vector2d& u0 = startInputMm_;
      if ((s.zMm - u0).cwiseAbs().maxCoeff() <= options_.positionToleranceMm &&
          (s.zCmdMm - u0).cwiseAbs().maxCoeff() <= 1e-9) {
        beginRunning(truthBuffer_[i].has_value());
      } else if (s.tS - positioningSinceS_ > options_.positionTimeoutS) {
        fail("the fingertips did not reach the start position (" + std::to_string(u0.x()) + ", " +
                 std::to_string(u0.y()) + ") mm within " +
                 std::to_string(options_.positionTimeoutS) + " s",
             {RunFailureCode::kPositioningTimeout, options_.positionTimeoutS, u0.x(), u0.y()});
      }
      continue;
    }
    if (state_ != RunState::kRunning) break;
    const double t0 = planStart_->load();
    if (std::isnan(t0) || s.tS < t0) continue;  // produced before the plan started
    // Plan time, rounded to the nanosecond so that whole sample periods read as such in the CSV.
    const double t = std::round((s.tS - t0) * 1e9) * 1e-9;
    if (firstRowS_ < 0.0) firstRowS_ = t;
    if (t - firstRowS_ > options_.durationS + 1e-9) {
      finish();
      break;
    }
    Sample runSample = s;
    runSample.tS = t;
    if (identifiedCorrection_) {
      if (runSample.hasRawImu) {  // corrected by the hand: correct the raw readings once
        runSample.gyroDps = runSample.gyroRawDps;
        runSample.accG = runSample.accRawG;
      }
      applyImuCorrection(*identifiedCorrection_, runSample);
    }
    // Dead reckoning starts where the model puts the contact point at the first sample: through
    // the map the plan was made with (the exact plan lands on the reference by construction).
    const Eigen::Vector2d Xce0 = options_.plan.inverse == InverseKind::kExact
                                     ? resolved_.referenceAt(t)
                                     : map_.forward(s.zMm);
    BenchRow bench;
    CyclePosition cycle;
    if (feedback_) {
      const long completed = evaluator_->cycles().completed();
      cycle = feedback_->positionAt(t);
      bench = evaluator_->add(runSample, feedback_->referenceAt(t), Xce0, cycle);
      if (evaluator_->cycles().completed() > completed) {
        feedback_->cycleCompleted(evaluator_->cycles().last());
      }
      feedback_->add(bench);
      bench.commandMm = feedback_->commandAt(t);
    } else {
      cycle = fixedCyclePosition(t, resolved_.periodS);
      bench = evaluator_->add(runSample, resolved_.referenceAt(t), Xce0, cycle);
    }
    // The plant's truth joins the row only here, after everything that controls has had it.
    SessionRow row(std::move(bench), std::move(truthBuffer_[i]));
    if (row.truth) truth_->add(t, cycle, row.XcrMm, *row.truth);
    lastCommandMm_ = s.zCmdMm;
    recorder_.append(row);
    rows.push_back(row);
    if (t - firstRowS_ >= options_.durationS - 1e-9) {
      finish();
      break;
    }
  }
  if (state_ == RunState::kRunning && recorder_.isOpen()) {
    if (std::string e = recorder_.error(); !e.empty()) {
      fail("recording: " + e, {RunFailureCode::kRecording, 0, 0, 0, e});
    }
  }
  if (state_ == RunState::kPositioning || state_ == RunState::kRunning) {
    const HandStatus status = hand_.status();
    if (!status.torqueOn) {
      // The hand names the watchdog or fault that cut the torque; session.json keeps it apart.
      torqueOffCause_ = status.torqueOffCause.empty() ? status.message : status.torqueOffCause;
      fail("torque went off during the run" +
               (torqueOffCause_.empty() ? std::string() : ": " + torqueOffCause_),
           {RunFailureCode::kTorqueOff, 0, 0, 0, torqueOffCause_});
    }
  }
  return rows;
}

RunSummary RunController::summary() const {
  RunSummary s = evaluator_ ? evaluator_->summary() : RunSummary{};
  s.droppedFrames = done() ? finalDropped_ : hand_.status().droppedFrames - droppedAtStart_;
  s.session = recorder_.dir().empty() ? std::string() : recorder_.dir().string();
  if (feedback_) {
    s.cycles = static_cast<int>(evaluator_->cycles().completed());
    s.controller = feedback_->status();
  }
  if (truth_) s.truth = truth_->summary();
  return s;
}

void RunController::stop() {
  if (state_ == RunState::kPositioning || state_ == RunState::kRunning) finish();
}

void RunController::finish() {
  finalDropped_ = hand_.status().droppedFrames - droppedAtStart_;
  state_ = RunState::kFinished;
  hand_.setTargets(lastCommandMm_);  // hold where the plan ended
  if (!recorder_.isOpen()) return;
  // A write error the recorder met since the last poll means the run did not record: say so in
  // session.json too.
  std::string error = recorder_.error();
  const std::string closeError = recorder_.close(
      toSessionSummary(this->summary(), error.empty() ? "" : "recording: " + error));
  if (error.empty()) error = closeError;
  if (!error.empty()) {
    error_ = "recording: " + error;
    failure_ = {RunFailureCode::kRecording, 0, 0, 0, error};
    state_ = RunState::kFailed;
  }
}

void RunController::fail(const std::string& message, RunFailure why) {
  const bool wasActive = state_ == RunState::kPositioning || state_ == RunState::kRunning;
  finalDropped_ = hand_.status().droppedFrames - droppedAtStart_;
  error_ = message;
  failure_ = std::move(why);
  state_ = RunState::kFailed;
  if (wasActive) hand_.setTargets(lastCommandMm_);
  if (recorder_.isOpen()) {
    SessionSummary summary = toSessionSummary(this->summary(), message);
    summary.torqueOffCause = torqueOffCause_;
    recorder_.close(summary);
  }
}

RunSummary RunController::runFor(const std::function<bool()>& cancelled) {
  if (state_ == RunState::kIdle && !start().empty()) return summary();
  using Clock = std::chrono::steady_clock;
  auto lastRows = Clock::now();
  while (!done()) {
    if (cancelled && cancelled()) {
      stop();
      break;
    }
    const bool progressed = !poll().empty() || !buffer_.empty();
    const auto now = Clock::now();
    if (done()) break;  // poll() ended it; a stall check now would overwrite why
    if (progressed) {
      lastRows = now;
    } else if (std::chrono::duration<double>(now - lastRows).count() > options_.stallTimeoutS) {
      fail("no samples from the hand for " + std::to_string(options_.stallTimeoutS) + " s",
           {RunFailureCode::kStalled, options_.stallTimeoutS});
      break;
    } else {
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
  }
  return summary();
}

RunSummary summarizeSession(const RecordedSession& session) {
  const SessionManifest& m = session.manifest;
  if (!m.parameters || !m.plan) {
    throw std::invalid_argument("session.json lacks the parameters or the plan of the run");
  }
  RunEvaluator evaluator(m.parameters->params, m.plan->periodS, m.plan->trackedBy());
  TruthFigures truth(m.plan->periodS);
  const auto& rows = session.samples.rows;
  for (const SessionRow& row : rows) {
    evaluator.add(row.sample, row.XcrMm, rows.front().XceMm);
    if (row.truth) {
      truth.add(row.sample.tS, fixedCyclePosition(row.sample.tS, m.plan->periodS), row.XcrMm,
                *row.truth);
    }
  }
  RunSummary s = evaluator.summary();
  s.truth = truth.summary();
  s.session = session.dir.string();
  if (m.summary && m.summary->controller) {
    // A feedback loop set the cycles' boundaries (its f may have changed), which the rows do not
    // hold: the figures per cycle are the ones the live run computed.
    s.cycles = m.summary->cycles;
    s.spinRateFinalDegPerS = m.summary->spinRateFinalDegPerS;
    s.trackingErrorFinalMm = m.summary->trackingErrorFinalMm;
    s.slipIndicator = m.summary->slipIndicator;
    s.controller = m.summary->controller;
    s.truth = m.summary->truth;
  }
  if (m.summary) {
    s.droppedFrames = m.summary->droppedFrames;
  } else if (rows.size() >= 3) {
    // A session cut short has no summary: count the gaps in the sample times instead.
    const double nominal = rows[1].sample.tS - rows[0].sample.tS;
    for (std::size_t i = 1; i < rows.size(); ++i) {
      const double gap = rows[i].sample.tS - rows[i - 1].sample.tS;
      if (nominal > 0.0) s.droppedFrames += std::max(0L, std::lround(gap / nominal) - 1);
    }
  }
  return s;
}

}  // namespace ballcloth::device
