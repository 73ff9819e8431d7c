// A feedback loop of the run control (docs/model.md section 12): it owns the input the hand
// follows and changes it from what the run measures, cycle by cycle. It sees only what a real
// bench gives: the rows (commanded and measured fingertip heights, the IMU's samples and the
// estimate made of them) and the figures of each completed cycle; the same code runs on the
// serial hand and on the simulated one.
//
// RunController (run_controller.h) holds at most one, made by makeFeedbackLoop(), and calls it
// from its own thread; the input function it hands to the hand shares only the loop's
// thread-safe schedule.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>

#include "device/recording/bench_row.h"
#include "device/recording/session_manifest.h"
#include "device/run/cycle_figures.h"
#include "device/run/feedback_options.h"
#include "device/run/run_plan.h"
#include "model/linear_map.h"
#include "model/params.h"

namespace ballcloth::device {

// The input as a function of plan time, safe to call from the hand's thread.
using PlanInput = std::function<Eigen::Vector2d(double tS)>;

class FeedbackLoop {
 public:
  virtual ~FeedbackLoop() = default;

  virtual PlanInput input() const = 0;
  // The reference Xcr(t) the run is scored against, mm.
  virtual Eigen::Vector2d referenceAt(double tS) const = 0;
  // The commanded contact path at t (the reference plus what the loop adds), mm.
  virtual Eigen::Vector2d commandAt(double tS) const = 0;
  // Which cycle t falls in (the loop may change the cycle's length).
  virtual CyclePosition positionAt(double tS) const = 0;
  // Every row of the run, in order.
  virtual void add(const BenchRow& row) = 0;
  // A cycle completed: the loop learns from it and schedules its next input.
  virtual void cycleCompleted(const CycleFigure& cycle) = 0;
  // Where it stands, for the summary and the operator.
  virtual SessionController status() const = 0;
};

struct FeedbackLoopCreation {
  std::unique_ptr<FeedbackLoop> loop;  // null when options.any() is false or on error
  std::string error;
};

// The loop the options ask for on a resolved plan (its map, geometry and travel).
FeedbackLoopCreation makeFeedbackLoop(const FeedbackOptions& options, const ResolvedPlan& plan,
                                      const model::LinearMap& map, const model::Params& params,
                                      double zLimitMm);

}  // namespace ballcloth::device
