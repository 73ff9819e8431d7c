// Writes a small file so that a crash leaves the old or the new one, never half of one: the text
// goes to path + ".tmp" beside it, which is then renamed over path. For the files a person keeps
// (the fingertip calibration, the identified model).
#pragma once

#include <string>

namespace ballcloth::device {

// Returns an error message naming the file (missing folder, disk full, rename refused), empty on
// success. The temporary file does not survive a failure.
std::string replaceFile(const std::string& path, const std::string& text);

}  // namespace ballcloth::device
