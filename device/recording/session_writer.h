// Records a session folder as a run goes (docs/hardware.md section 8):
//
//   DIR/session.json   parameters, plan, ports, calibration, program version, start time; rewritten
//                      at close() with the end time and the run's summary
//   DIR/samples.csv    one header line, then one SessionRow per line (session_row.h); plain comma
//                      CSV with numbers only, so pandas.read_csv and PlotJuggler load it as it is
//
// Rows are buffered and flushed to the disk (fflush + fsync) whenever the last flush is older than
// flushIntervalS of wall time (default 0.5 s), on flushIfDue(), flush() and on close(): a crash or a
// power cut loses at most the last second. An fsync can take tens of milliseconds, so a thread
// that must not stall (the GUI's) records through SessionRecorder (session_recorder.h), which runs
// this writer on a thread of its own. Not thread-safe; one writer per session.
#pragma once

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "device/recording/session_row.h"

namespace ballcloth::device {

// What session.json holds besides the rows. Any field may be empty/null.
struct SessionInfo {
  nlohmann::json parameters;   // model::Params and anything else the run used
  nlohmann::json plan;         // the plan (kind, rates, orbit, period)
  nlohmann::json ports;        // hand kind and its ports or simulation options
  nlohmann::json calibration;  // per-finger calibration, when the hand has one
  bool hasModelXc = false;     // write the Xc_model columns
};

// A folder name for a session started now: "YYYYMMDD-HHMMSS" (UTC) plus "-N" when it exists.
std::filesystem::path newSessionDir(const std::filesystem::path& parent);

class SessionWriter {
 public:
  SessionWriter() = default;
  ~SessionWriter();  // closes
  SessionWriter(const SessionWriter&) = delete;
  SessionWriter& operator=(const SessionWriter&) = delete;

  // Creates dir (and parents), writes session.json and the CSV header (handed to the kernel; the
  // first flush puts it on the disk). Returns an error message, empty on success.
  std::string open(const std::filesystem::path& dir, const SessionInfo& info);
  bool isOpen() const { return file_ != nullptr; }

  // Appends one row; returns false after a write error (error() says which).
  bool append(const SessionRow& row);
  void flushIfDue();
  // fflush + fsync now; returns false on a write error (error() says which).
  bool flush();
  // Flushes, closes the CSV and rewrites session.json with end_time and the summary (may be null).
  void close(const nlohmann::json& summary = nullptr);

  const std::filesystem::path& dir() const { return dir_; }
  long rowsWritten() const { return rows_; }  // appended (handed to the C library)
  long rowsDurable() const { return durableRows_; }  // on the disk at the last good flush
  const std::string& error() const { return error_; }
  void setFlushIntervalS(double s) { flushIntervalS_ = s; }

 private:
  void writeJson(const nlohmann::json& j);

  std::filesystem::path dir_;
  nlohmann::json json_;
  bool hasModelXc_ = false;
  std::FILE* file_ = nullptr;
  long rows_ = 0;
  long durableRows_ = 0;
  std::string error_;
  double flushIntervalS_ = 0.5;
  std::chrono::steady_clock::time_point lastFlush_;
};

}  // namespace ballcloth::device
