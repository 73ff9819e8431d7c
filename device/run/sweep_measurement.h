// What one run of a sweep (sweep_plan.h) measured, from its recorded session, so that every run is
// scored from what it recorded, by the same code whoever ran it (docs/model.md section 13):
//
//   radius_mm   the radius of the contact point's circle: the mean distance of the dead-reckoned
//               Xce from its centre (the mean Xce), over the rows of the whole cycles the run's
//               summary evaluates (0 <= t <= N / f);
//   spin_deg_s  the mean spin of the run's summary (summarizeSession, the same figure the run
//               printed): the net rotation over those whole cycles divided by their time, signed
//               (positive counter-clockwise, the way the plan turns the ball), so a run that
//               turned the ball the wrong way or not at all shows as such;
//   radius_true_mm, spin_true_deg_s  the same two by a simulated plant's truth (the recorded
//               *_true columns and the summary's truth), for judging the measured ones; none
//               when the session has no truth (a real bench).
#pragma once

#include "device/recording/session_reader.h"
#include "device/run/sweep_plan.h"
#include "device/run/sweep_table.h"

namespace ballcloth::device {

struct SweepMeasurement {
  bool ok = false;
  std::string error;  // names the session and what it lacks
  SweepRow row;
};

SweepMeasurement measureSweepRun(const RecordedSession& session, const SweepJob& job);

}  // namespace ballcloth::device
