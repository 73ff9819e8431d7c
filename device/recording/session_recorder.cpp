#include "device/recording/session_recorder.h"

#include <chrono>

namespace ballcloth::device {

namespace {
// Rows either buffer holds before it grows: 5 s at 200 Hz, far more than one flush interval.
constexpr std::size_t kReservedRows = 1024;
}  // namespace

SessionRecorder::~SessionRecorder() { close(); }

std::string SessionRecorder::open(const std::filesystem::path& dir, const SessionInfo& info) {
  close();
  {
    std::lock_guard lock(mutex_);
    pending_.clear();
    closing_ = false;
    error_.clear();
    durable_ = 0;
  }
  appended_ = 0;
  writer_.setFlushIntervalS(flushIntervalS_);
  if (std::string e = writer_.open(dir, info); !e.empty()) {
    writer_.close();
    return e;
  }
  pending_.reserve(kReservedRows);
  batch_.reserve(kReservedRows);
  thread_ = std::thread([this] { run(); });
  return {};
}

void SessionRecorder::append(const SessionRow& row) {
  if (!isOpen()) return;
  std::lock_guard lock(mutex_);
  if (!error_.empty()) return;  // the recording stopped; the caller hears of it through error()
  pending_.push_back(row);
  ++appended_;
}

std::string SessionRecorder::error() const {
  std::lock_guard lock(mutex_);
  return error_;
}

long SessionRecorder::rowsDurable() const {
  std::lock_guard lock(mutex_);
  return durable_;
}

std::string SessionRecorder::close(const std::optional<SessionSummary>& summary) {
  if (!thread_.joinable()) return {};
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  wake_.notify_all();
  thread_.join();  // the thread has written and flushed every queued row (or stopped at an error)
  writer_.close(summary);
  std::lock_guard lock(mutex_);
  if (error_.empty() && !writer_.error().empty()) failLocked(writer_.error());
  if (error_.empty()) durable_ = writer_.rowsDurable();
  return error_;
}

// mutex_ held.
void SessionRecorder::failLocked(const std::string& writerError) {
  error_ = writerError + "; recording stopped, the first " + std::to_string(durable_) +
           " rows are on the disk";
  pending_.clear();
}

void SessionRecorder::run() {
  const auto interval = std::chrono::duration<double>(flushIntervalS_);
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait_for(lock, interval, [this] { return closing_; });
    const bool closing = closing_;
    batch_.swap(pending_);  // batch_ was empty: the caller carries on into a buffer with capacity
    lock.unlock();
    for (const SessionRow& row : batch_) {
      if (!writer_.append(row)) break;
    }
    const bool wrote = !batch_.empty();
    batch_.clear();
    if (wrote && writer_.error().empty()) writer_.flush();
    lock.lock();
    if (!writer_.error().empty()) {
      failLocked(writer_.error());
      return;
    }
    durable_ = writer_.rowsDurable();
    if (closing) return;
  }
}

}  // namespace ballcloth::device
