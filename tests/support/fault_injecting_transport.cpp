#include "tests/support/fault_injecting_transport.h"

#include <algorithm>
#include <array>
#include <cstring>

namespace ballcloth::device {
namespace {

// Large enough that one inner read returns a whole chunk, so a packet is never split in two.
constexpr std::size_t kInnerReadSize = 4096;
constexpr std::uint8_t kCorruptionMask = 0x5A;

}  // namespace

FaultInjectingTransport::FaultInjectingTransport(std::unique_ptr<Transport> inner,
                                                 std::shared_ptr<Clock> clock)
    : inner_(std::move(inner)), clock_(std::move(clock)) {}

std::string FaultInjectingTransport::path() const { return inner_->path(); }

TransportStatus FaultInjectingTransport::open(int baud) {
  {
    std::lock_guard lock(mutex_);
    if (unplugged_) return {TransportError::kNotFound, inner_->path() + ": unplugged"};
  }
  TransportStatus s = inner_->open(baud);
  if (s.ok()) {
    std::lock_guard lock(mutex_);
    lastError_ = {};
    staged_.clear();
  }
  return s;
}

TransportStatus FaultInjectingTransport::setBaud(int baud) { return inner_->setBaud(baud); }

int FaultInjectingTransport::baud() const { return inner_->baud(); }

void FaultInjectingTransport::close() { inner_->close(); }

bool FaultInjectingTransport::isOpen() const { return inner_->isOpen(); }

IoResult FaultInjectingTransport::failLocked(TransportError error, const char* what) {
  if (lastError_.ok()) lastError_ = {error, inner_->path() + ": " + what};
  return {0, error};
}

IoResult FaultInjectingTransport::write(std::span<const std::uint8_t> bytes) {
  Bytes damaged;
  {
    std::lock_guard lock(mutex_);
    if (unplugged_) return failLocked(TransportError::kDisconnected, "unplugged");
    if (dropWrites_ > 0) {
      --dropWrites_;
      return {bytes.size(), TransportError::kNone};
    }
    if (corruptWrites_ > 0 && !bytes.empty()) {
      --corruptWrites_;
      damaged.assign(bytes.begin(), bytes.end());
      damaged.back() ^= kCorruptionMask;
    }
  }
  if (!damaged.empty()) {
    const IoResult r = inner_->write(damaged);
    return {r.ok() ? bytes.size() : r.bytes, r.error};
  }
  return inner_->write(bytes);
}

void FaultInjectingTransport::stageLocked(Bytes chunk) {
  if (silent_) {
    ++droppedReplies_;
    return;
  }
  PacketFault fault = PacketFault::kPass;
  if (!schedule_.empty()) {
    fault = schedule_.front();
    schedule_.pop_front();
  }
  if (fault == PacketFault::kDrop) {
    ++droppedReplies_;
    return;
  }
  if (fault == PacketFault::kCorrupt && !chunk.empty()) chunk.back() ^= kCorruptionMask;
  if (fault == PacketFault::kTruncate) chunk.resize(chunk.size() - std::min(truncation_, chunk.size()));
  const std::size_t lost = std::min(droppedBytesLeft_, chunk.size());
  droppedBytesLeft_ -= lost;
  chunk.erase(chunk.begin(), chunk.begin() + static_cast<std::ptrdiff_t>(lost));
  const double due = clock_->nowS() + (fault == PacketFault::kDelay
                                           ? std::chrono::duration<double>(delay_).count()
                                           : 0.0);
  // Kept in the order they fall due: a packet sent after a delayed one may overtake it.
  auto at = std::upper_bound(staged_.begin(), staged_.end(), due,
                             [](double t, const Staged& s) { return t < s.dueAtS; });
  if (!chunk.empty()) at = staged_.insert(at, {std::move(chunk), 0, due});
  if (!injectBefore_.empty()) {
    staged_.insert(at, {std::move(injectBefore_), 0, due});
    injectBefore_.clear();
  }
}

IoResult FaultInjectingTransport::read(std::span<std::uint8_t> buffer,
                                       std::chrono::milliseconds timeout) {
  const double deadlineS = clock_->nowS() + std::chrono::duration<double>(timeout).count();
  std::array<std::uint8_t, kInnerReadSize> incoming{};
  while (true) {
    auto wait = clock_->msUntil(deadlineS);
    {
      std::lock_guard lock(mutex_);
      if (unplugged_) return failLocked(TransportError::kDisconnected, "unplugged");
      if (!staged_.empty()) {
        Staged& front = staged_.front();
        if (front.dueAtS <= clock_->nowS()) {
          std::size_t n = std::min(buffer.size(), front.bytes.size() - front.offset);
          if (maxBytesPerRead_ > 0) n = std::min(n, maxBytesPerRead_);
          std::memcpy(buffer.data(), front.bytes.data() + front.offset, n);
          front.offset += n;
          if (front.offset == front.bytes.size()) staged_.pop_front();
          return {n, TransportError::kNone};
        }
        // Wake when the delayed packet falls due, even if the device sends nothing else.
        wait = std::min(wait, std::max(clock_->msUntil(front.dueAtS), std::chrono::milliseconds(1)));
      }
    }
    if (wait.count() <= 0) return {0, TransportError::kNone};
    const IoResult r = inner_->read(incoming, wait);
    if (!r.ok()) return r;
    if (r.bytes == 0) continue;
    std::lock_guard lock(mutex_);
    stageLocked(Bytes(incoming.begin(), incoming.begin() + static_cast<std::ptrdiff_t>(r.bytes)));
  }
}

void FaultInjectingTransport::flushInput() {
  {
    std::lock_guard lock(mutex_);
    const double now = clock_->nowS();
    std::erase_if(staged_, [&](const Staged& s) { return s.dueAtS <= now; });
  }
  inner_->flushInput();
}

TransportStatus FaultInjectingTransport::lastError() const {
  {
    std::lock_guard lock(mutex_);
    if (!lastError_.ok()) return lastError_;
  }
  return inner_->lastError();
}

void FaultInjectingTransport::scheduleReplies(const std::vector<PacketFault>& faults) {
  std::lock_guard lock(mutex_);
  schedule_.insert(schedule_.end(), faults.begin(), faults.end());
}

void FaultInjectingTransport::repeat(PacketFault fault, int count) {
  scheduleReplies(std::vector<PacketFault>(static_cast<std::size_t>(std::max(count, 0)), fault));
}

void FaultInjectingTransport::setTruncation(std::size_t bytes) {
  std::lock_guard lock(mutex_);
  truncation_ = bytes;
}

void FaultInjectingTransport::setDelay(std::chrono::milliseconds delay) {
  std::lock_guard lock(mutex_);
  delay_ = delay;
}

void FaultInjectingTransport::dropReplyBytes(std::size_t count) {
  std::lock_guard lock(mutex_);
  droppedBytesLeft_ += count;
}

void FaultInjectingTransport::injectBeforeNextReply(Bytes bytes) {
  std::lock_guard lock(mutex_);
  injectBefore_.insert(injectBefore_.end(), bytes.begin(), bytes.end());
}

void FaultInjectingTransport::setSilent(bool silent) {
  std::lock_guard lock(mutex_);
  silent_ = silent;
}

void FaultInjectingTransport::setMaxBytesPerRead(std::size_t maxBytes) {
  std::lock_guard lock(mutex_);
  maxBytesPerRead_ = maxBytes;
}

void FaultInjectingTransport::dropWrites(int count) {
  std::lock_guard lock(mutex_);
  dropWrites_ += count;
}

void FaultInjectingTransport::corruptWrites(int count) {
  std::lock_guard lock(mutex_);
  corruptWrites_ += count;
}

void FaultInjectingTransport::unplug() {
  std::lock_guard lock(mutex_);
  unplugged_ = true;
  staged_.clear();
}

void FaultInjectingTransport::replug() {
  std::lock_guard lock(mutex_);
  unplugged_ = false;
}

int FaultInjectingTransport::droppedReplies() const {
  std::lock_guard lock(mutex_);
  return droppedReplies_;
}

}  // namespace ballcloth::device
