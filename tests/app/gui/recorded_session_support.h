// Recorded sessions for the GUI tests that replay or identify one: short runs on the simulated
// hand, as fast as it computes.
#pragma once

#include <filesystem>
#include <vector>

#include "device/recording/session_row.h"

#include "device/simulation/bench_model.h"

namespace ballcloth::gui {

// Records a 4 s circle orbit under parent; returns the session folder (empty on failure, together
// with a GoogleTest failure).
std::filesystem::path recordOrbitSession(const std::filesystem::path& parent);

// Records an 8 s ellipse orbit (eta 1, 10 mm, 0.5 Hz) with orbit learning on, so that every row
// carries the contact path the loop commanded; liveRows, when given, receives the live run's rows.
std::filesystem::path recordLearningOrbitSession(const std::filesystem::path& parent,
                                                 std::vector<device::SessionRow>* liveRows = nullptr);

// Records an excitation run (PlanKind::kExcite, as `ballcloth-cli run --excite`) of `seconds` on
// the simulated bench `bench` under parent, for identification.
std::filesystem::path recordExcitationSession(const std::filesystem::path& parent, double seconds,
                                              const device::BenchModel& bench = {});

}  // namespace ballcloth::gui
