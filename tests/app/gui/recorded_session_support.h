// A recorded session for the GUI tests that replay one: a short orbit run on the simulated hand, as
// fast as it computes.
#pragma once

#include <filesystem>

namespace ballcloth::gui {

// Records a 4 s circle of 4 mm at 0.5 Hz under parent; returns the session folder (empty on error,
// with a GoogleTest failure).
std::filesystem::path recordOrbitSession(const std::filesystem::path& parent);

}  // namespace ballcloth::gui
