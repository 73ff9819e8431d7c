// Makes an open file fail like a full disk, for tests of write-error handling that must also fail
// for root (which ignores permissions): the process's descriptor of the file is replaced by one of
// /dev/full, so every later write to it fails with ENOSPC while everything already written stays in
// the real file.
#pragma once

#include <filesystem>
#include <string>

namespace ballcloth::device {

// Returns an error message, empty on success (the file was open in this process and now points to
// /dev/full).
std::string redirectOpenFileToDevFull(const std::filesystem::path& file);

}  // namespace ballcloth::device
