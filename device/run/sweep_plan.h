// The spin-rate sweep (docs/model.md section 13, after the paper's Fig. 12): spin targets from a
// fraction of a degree to tens of degrees per second, each run a few times, each run a normal
// recorded spin session. This file holds what a sweep asks for and what the planner predicts for
// each target:
//
//   f        the requested f (0.5 Hz by default, our choice), or for a target whose finger
//            amplitude exceeds the travel at that f the lowest f that fits (SpinPlan::fMinHz),
//            rounded up to 1 mHz;
//   seconds  (cycles + 1/4) / f: a quarter cycle beyond the last whole one, so that the samples
//            reach its end whatever the IMU rate (above 4 f) and the run's summary evaluates
//            exactly `cycles` whole cycles;
//   radius_planned_mm   the planned circle C of the contact point in the cloth;
//   spin_planned_deg_s  the spin the plan gives, dtheta_r f (= the target when it fits).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/linear_map.h"
#include "model/params.h"

namespace ballcloth::device {

// Which feedback a sweep runs: open loop, closed loop, or each target both ways.
enum class SweepLoops { kOpen, kClosed, kBoth };

struct SweepRequest {
  std::vector<double> targetsDegPerS;  // > 0 each
  int repeats = 1;                     // >= 1
  SweepLoops loops = SweepLoops::kOpen;
  // Our choices for the sweep, taken from the paper's worked example (10 deg/s at 0.5 Hz for four
  // cycles, the default spin) and its orbit experiments (0.5 Hz).
  double fHz = 0.5;
  int cycles = 4;  // whole cycles per run, >= 1
};

// The default targets: 12 rates evenly spaced on a log scale over the range of the paper's sweep
// (Fig. 12), 0.06 to 15 deg/s, rounded to two significant digits (0.06, 0.099, ..., 9.1, 15). The
// range is the paper's; the count and the spacing are ours. The default of ballcloth-cli sweep and
// of the GUI's Experiments tab.
std::vector<double> paperSweepTargets();

// A message naming the option (--spin-deg-s, --repeats, --f, --cycles) and the bad value, or
// nothing.
std::optional<std::string> validate(const SweepRequest& r);

// What the planner predicts for one target.
struct SweepTargetPlan {
  bool ok = false;
  std::string error;  // why no f in (0, 10] Hz fits the target
  double targetDegPerS = 0.0;
  double fHz = 0.0;       // the f the runs use
  bool fRaised = false;   // the requested f did not fit and f is the lowest that does
  double seconds = 0.0;   // run time: (cycles + 1/4) / f
  double radiusPlannedMm = 0.0;
  double spinPlannedDegPerS = 0.0;
};

SweepTargetPlan planSweepTarget(double targetDegPerS, double fHz, int cycles,
                                const model::LinearMap& map, const model::Params& params,
                                double zLimitMm);

// One run of a sweep: its target plan, repeat number (1-based) and loop.
struct SweepJob {
  SweepTargetPlan target;
  int repeat = 1;
  bool closedLoop = false;
};

// The runs in the order they are started: target by target, each loop, each repeat. Fails (the
// error of the first target that has no plan) when a target cannot be planned.
struct SweepSchedule {
  bool ok = false;
  std::string error;
  std::vector<SweepJob> jobs;
};
SweepSchedule scheduleSweep(const SweepRequest& r, const model::LinearMap& map,
                            const model::Params& params, double zLimitMm);

// The model's curve for a figure: `points` targets spaced evenly on a log scale from lo to hi
// (> 0), each planned as the sweep plans it (the f rule included); targets without a plan are left
// out.
std::vector<SweepTargetPlan> sweepModelCurve(double loDegPerS, double hiDegPerS, double fHz,
                                             const model::LinearMap& map,
                                             const model::Params& params, double zLimitMm,
                                             int points = 80);

// "open", "closed", "both"; nothing for another word.
std::optional<SweepLoops> sweepLoopsFromString(const std::string& s);

}  // namespace ballcloth::device
