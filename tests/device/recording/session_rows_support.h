// Rows and files for the recording tests: distinct, awkward numbers in every column (thirds, tiny
// and huge exponents, a sign flip) so a round trip that is not exact shows.
#pragma once

#include <filesystem>
#include <string>

#include "device/recording/session_row.h"

namespace ballcloth::device {

// Row i of a 50 Hz run: t_s = 0.02 (i + 1), with the model's Xc.
SessionRow makeTestRow(int i);
// A fresh (removed) folder under the temp directory, unique to this process.
std::filesystem::path freshTestDir(const std::string& name);
std::string slurp(const std::filesystem::path& p);
// GoogleTest expectations that got equals want in every column, exactly.
void expectSameRow(const SessionRow& got, const SessionRow& want);

}  // namespace ballcloth::device
