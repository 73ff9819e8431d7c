// Records a session without touching the disk on the caller's thread (the GUI's UI thread
// polls the run every 20 ms and must never stall over 50 ms; an fsync can take tens of ms).
//
// The caller's append() only copies the row into a queue under a mutex; a writer thread owned by
// the recorder wakes every flushIntervalS (default 0.5 s), takes the whole queue by swapping it
// with its own buffer (both keep their capacity, so a steady run allocates nothing per row), and
// formats, writes and flushes it (fflush + fsync) through a SessionWriter. The guarantees are the
// writer's: a crash or a power cut loses at most the last second; close() writes every queued row,
// rewrites session.json with the summary and joins the thread.
//
// A write error (disk full, the folder removed) stops the recording: error() says so from then on,
// with how many rows are safely on the disk; rows appended after it are dropped, the file keeps
// everything flushed before it, and close() still writes session.json when the folder allows.
//
// open(), append(), close() and the accessors are for one caller thread; error() and rowsDurable()
// may be read from any thread.
#pragma once

#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "device/recording/session_row.h"
#include "device/recording/session_writer.h"

namespace ballcloth::device {

class SessionRecorder {
 public:
  SessionRecorder() = default;
  ~SessionRecorder();  // closes
  SessionRecorder(const SessionRecorder&) = delete;
  SessionRecorder& operator=(const SessionRecorder&) = delete;

  // Creates the folder, session.json and the CSV header on the calling thread (no fsync), then
  // starts the writer thread. Returns an error message, empty on success.
  std::string open(const std::filesystem::path& dir, const SessionInfo& info);
  bool isOpen() const { return thread_.joinable(); }

  // Queues one row; never waits for the disk. Dropped once a write error has been reported.
  void append(const SessionRow& row);
  // The write error that stopped the recording, empty while all is well.
  std::string error() const;
  // Writes every queued row, closes the CSV, rewrites session.json with end_time and the summary
  // (when given), joins the thread. Returns the error that stopped the recording (or that closing
  // met), empty when everything reached the disk.
  std::string close(const std::optional<SessionSummary>& summary = std::nullopt);

  const std::filesystem::path& dir() const { return writer_.dir(); }
  long rowsAppended() const { return appended_; }
  // Rows on the disk at the last good flush.
  long rowsDurable() const;
  // Before open(): how often the thread writes and fsyncs.
  void setFlushIntervalS(double s) { flushIntervalS_ = s; }

 private:
  void run();
  void failLocked(const std::string& writerError);

  SessionWriter writer_;  // touched only by the thread while it runs
  double flushIntervalS_ = 0.5;
  long appended_ = 0;
  std::thread thread_;

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  // Guarded by mutex_.
  std::vector<SessionRow> pending_;  // appended, not yet taken by the thread
  bool closing_ = false;
  std::string error_;
  long durable_ = 0;

  std::vector<SessionRow> batch_;  // the thread's side of the swap
};

}  // namespace ballcloth::device
