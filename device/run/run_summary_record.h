// A run's summary (run_evaluator.h) as session.json records it (SessionSummary of
// device/recording/session_manifest.h): the recording layer cannot see the run control above it,
// so the run control hands its figures down in the manifest's own type. The CLI's JSON of a
// summary is the manifest's, so the two never disagree on a key.
#pragma once

#include <string>

#include "device/recording/session_manifest.h"
#include "device/run/run_evaluator.h"

namespace ballcloth::device {

// error: why the run failed, empty when it finished.
SessionSummary toSessionSummary(const RunSummary& s, const std::string& error = {});

}  // namespace ballcloth::device
