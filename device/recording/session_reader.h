// Reads a recorded session folder (session_writer.h) back. The CSV parser is pure (text in, rows or
// an error out) so it can be fuzzed and tested without files.
//
// A damaged file is refused with the 1-based line number and what is wrong there (bad number, wrong
// field count, unknown header, t_s not finite or not increasing). A last line without its newline is the torn tail of a write cut
// short by a crash: it is skipped and the result says so (tornLastLine, note).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "device/recording/session_row.h"

namespace ballcloth::device {

struct SamplesCsv {
  bool ok = false;
  std::string error;  // for a person, includes the line number
  int errorLine = 0;  // 1-based; 0 when ok
  std::vector<SessionRow> rows;
  bool hasModelXc = false;
  bool tornLastLine = false;
  std::string note;  // e.g. the torn last line that was skipped
};

SamplesCsv parseSamplesCsv(std::string_view text);

struct RecordedSession {
  bool ok = false;
  std::string error;
  std::filesystem::path dir;
  nlohmann::json info;  // session.json as written
  SamplesCsv samples;
};

RecordedSession readSession(const std::filesystem::path& dir);

}  // namespace ballcloth::device
