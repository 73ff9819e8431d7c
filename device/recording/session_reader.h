// Reads a recorded session folder (session_writer.h) back. The CSV parser is pure (text in, rows or
// an error out) so it can be fuzzed and tested without files.
//
// A damaged file is refused with the 1-based line number and what is wrong there (bad number and
// its column, wrong field count, unknown header, t_s not finite or not increasing); a header with
// an optional column group cut short, out of order or with a column unknown names that column.
// Sessions written before a group existed (without its columns) read as they always did. A last
// line without its newline is the torn tail of a write cut short by a crash: it is skipped and the
// result says so (tornLastLine, note). session.json is read as a SessionManifest
// (session_manifest.h): the sessions of every schema so far load, a damaged or newer one is
// refused with the field that is wrong.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "device/recording/session_manifest.h"
#include "device/recording/session_row.h"

namespace ballcloth::device {

struct SamplesCsv {
  bool ok = false;
  std::string error;  // for a person, includes the line number
  int errorLine = 0;  // 1-based; 0 when ok
  std::vector<SessionRow> rows;
  // The rows carry a simulated plant's truth: the *_true columns, or the contact point alone from
  // a session that has the older Xc_model columns (legacyTruth).
  bool hasTruth = false;
  bool legacyTruth = false;
  bool hasRawImu = false;   // the raw IMU columns (the readings were corrected)
  bool hasCommand = false;  // the command columns (the run had a feedback loop)
  bool tornLastLine = false;
  std::string note;  // e.g. the torn last line that was skipped
};

SamplesCsv parseSamplesCsv(std::string_view text);

struct RecordedSession {
  bool ok = false;
  std::string error;
  std::filesystem::path dir;
  SessionManifest manifest;  // session.json, in any schema this program reads
  SamplesCsv samples;
};

RecordedSession readSession(const std::filesystem::path& dir);

}  // namespace ballcloth::device
