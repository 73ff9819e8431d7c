// How ballcloth-cli run and replay print a run's summary: JSON for scripts (device::toJson) or
// lines for a person.
#pragma once

#include <ostream>

#include "device/run/run_evaluator.h"

namespace ballcloth::cli {

void printRunSummary(std::ostream& out, const device::RunSummary& s, bool json);

}  // namespace ballcloth::cli
