// Records a session folder as a run goes (docs/hardware.md section 8):
//
//   DIR/session.json   the manifest (session_manifest.h): parameters, plan, ports, calibration,
//                      program version, start time; rewritten at close() with the end time, the
//                      rows and the run's summary
//   DIR/samples.csv    one header line, then one SessionRow per line (session_row.h); plain comma
//                      CSV with numbers only, so pandas.read_csv and PlotJuggler load it as it is
//
// Rows are buffered and flushed to the disk (fflush + fsync) whenever the last flush is older than
// flushIntervalS of wall time (default 0.5 s), on flushIfDue(), flush() and on close(): a crash or
// a power cut loses at most the last second. An fsync can take tens of milliseconds, so a thread
// that must not stall (the GUI's) records through SessionRecorder (session_recorder.h), which runs
// this writer on a thread of its own. Not thread-safe; one writer per session.
#pragma once

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "device/recording/session_manifest.h"
#include "device/recording/session_row.h"

namespace ballcloth::device {

// What the caller knows of a session when it opens it (session_manifest.h); any field may be
// absent. The writer adds the program version, the times, the columns, the rows and the summary.
struct SessionInfo {
  std::optional<SessionParameters> parameters;  // geometry, fitted map, duration, travel limit
  std::optional<SessionPlan> plan;              // the plan and its resolved period
  std::optional<SessionPorts> ports;            // which hand, on which ports or options
  std::optional<dxl::FingertipCalibration> calibration;  // the serial hand's, when it has one
  // The hand is a simulated plant: write its truth (the *_true columns, session_row.h) with each
  // row's SessionRow::truth.
  bool hasTruth = false;
  // The correction the hand applied to the IMU's readings; with one, the raw readings are written
  // too (the raw columns of session_row.h).
  std::optional<ImuCorrection> imuCorrection;
  // The run has a feedback loop: write the command columns (Xcc_mm, Ycc_mm, session_row.h) with
  // each row's commandMm.
  bool hasCommand = false;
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
  // Flushes, closes the CSV and rewrites session.json with end_time, the rows and the summary.
  void close(const std::optional<SessionSummary>& summary = std::nullopt);

  const std::filesystem::path& dir() const { return dir_; }
  long rowsWritten() const { return rows_; }         // appended (handed to the C library)
  long rowsDurable() const { return durableRows_; }  // on the disk at the last good flush
  const std::string& error() const { return error_; }
  const SessionManifest& manifest() const { return manifest_; }
  void setFlushIntervalS(double s) { flushIntervalS_ = s; }

 private:
  void writeManifest();

  std::filesystem::path dir_;
  SessionManifest manifest_;
  bool hasTruth_ = false;
  bool hasRawImu_ = false;
  bool hasCommand_ = false;
  std::FILE* file_ = nullptr;
  long rows_ = 0;
  long durableRows_ = 0;
  std::string error_;
  double flushIntervalS_ = 0.5;
  std::chrono::steady_clock::time_point lastFlush_;
};

}  // namespace ballcloth::device
