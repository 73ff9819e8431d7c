// Runs a plan with or without a feedback loop on the in-process simulated hand at time scale 0 and
// keeps what the feedback tests look at: the summary, the rows and every completed cycle.
#pragma once

#include <filesystem>
#include <functional>
#include <vector>

#include "device/hand/simulated_hand_options.h"
#include "device/run/run_controller.h"

namespace ballcloth::device {

struct FeedbackRun {
  RunSummary summary;
  RunState state = RunState::kIdle;
  std::string error;
  std::vector<SessionRow> rows;
  std::vector<CycleFigure> cycles;
  std::vector<SessionController> statuses;  // the loop's status after each cycle
  double maxCommandStepMm = 0.0;            // largest |zCmd(i) - zCmd(i-1)| between rows
  double maxCommandMm = 0.0;                // largest |zCmd|
  std::filesystem::path session;            // the recorded session folder; empty: not recorded
};

// The options of a hand that computes as fast as it can, with the given spin efficiency and noise.
SimulatedHandOptions fastHand(double spinEfficiency, double noiseDps = 0.0);

// The same on the simulated bench's "paper" preset (a calibrated model, not data).
SimulatedHandOptions paperHand();

// Records the run under recordParent unless it is empty; adjust, when given, changes the run's
// options last (an identified model, the estimate it tracks by).
FeedbackRun runWithFeedback(const SimulatedHandOptions& hand, const RunPlan& plan, double seconds,
                            const FeedbackOptions& feedback,
                            const std::filesystem::path& recordParent = {},
                            const std::function<void(RunOptions&)>& adjust = {});

// The run's final tracking error by the simulated plant's truth (summary.truth), mm; NaN (and a
// test failure) when the run has no truth.
double trueFinalErrorMm(const FeedbackRun& run);

RunPlan spinPlan(double degPerS, double fHz);
RunPlan orbitPlan(model::OrbitType type, double param, double amplitudeMm, double fHz);

// The first cycle from which every later cycle's spin is within `fraction` of target; -1: never.
long settledFrom(const std::vector<CycleFigure>& cycles, double targetDegPerS, double fraction);

}  // namespace ballcloth::device
