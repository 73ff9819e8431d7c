// One run of a spin-rate sweep (sweep_plan.h) in this process: a hand made from the options, the
// job's spin plan run and recorded by RunController under recordParent, and the recorded session
// scored by measureSweepRun. No program runs a sweep this way today: ballcloth-cli runs each job
// through `run` in a child process, and the GUI's Experiments tab runs ballcloth-cli sweep.
#pragma once

#include <filesystem>
#include <functional>

#include "device/hand/hand_factory.h"
#include "device/run/sweep_measurement.h"

namespace ballcloth::device {

// Blocks for the run. cancelled: asked between polls; true: a cancelled run stops, its partial session
// stays on disk, and the result says "cancelled" (ok = false).
SweepMeasurement runSweepSession(const SweepJob& job, const HandOptions& hand,
                                 const std::filesystem::path& recordParent,
                                 const std::function<bool()>& cancelled);

}  // namespace ballcloth::device
