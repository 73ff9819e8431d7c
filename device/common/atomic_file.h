// Writing a small file so that a crash leaves the old or the new one, never half of one
// (docs/style.md section 2): the text goes to PATH.tmp beside it, which is then renamed over PATH.
// The calibration and the bench profile are saved this way.
#pragma once

#include <string>
#include <string_view>

namespace ballcloth::device {

// Returns the error for a person (which file, what to check), empty on success. Nothing is left
// behind on failure.
std::string writeFileAtomically(const std::string& path, std::string_view text);

}  // namespace ballcloth::device
