#include "tests/support/fake_transport.h"

#include <algorithm>
#include <cstring>

namespace ballcloth::device {

FakeTransport::FakeTransport(std::string path, std::shared_ptr<Clock> clock)
    : clock_(std::move(clock)), path_(std::move(path)) {}

std::string FakeTransport::path() const { return path_; }

void FakeTransport::setErrorLocked(TransportError error, std::string message) {
  if (lastError_.ok()) lastError_ = {error, std::move(message)};
}

TransportStatus FakeTransport::open(int baud) {
  std::function<void(FakeTransport&, int)> listener;
  {
    std::lock_guard lock(mutex_);
    ++openCount_;
    if (nextOpenError_ != TransportError::kNone) {
      const TransportError e = nextOpenError_;
      nextOpenError_ = TransportError::kNone;
      return {e, path_ + ": injected open failure (" + toString(e) + ")"};
    }
    if (baud <= 0) return {TransportError::kBadSettings, path_ + ": baud must be positive"};
    open_ = true;
    unplugged_ = false;
    baud_ = baud;
    lastError_ = {};
    listener = baudListener_;
  }
  if (listener) listener(*this, baud);
  return {};
}

TransportStatus FakeTransport::setBaud(int baud) {
  std::function<void(FakeTransport&, int)> listener;
  {
    std::lock_guard lock(mutex_);
    if (!open_) return {TransportError::kNotOpen, path_ + " is not open"};
    if (baud <= 0) return {TransportError::kBadSettings, path_ + ": baud must be positive"};
    baud_ = baud;
    listener = baudListener_;
  }
  if (listener) listener(*this, baud);
  return {};
}

int FakeTransport::baud() const {
  std::lock_guard lock(mutex_);
  return baud_;
}

void FakeTransport::close() {
  std::lock_guard lock(mutex_);
  open_ = false;
  inputArrived_.notify_all();
}

bool FakeTransport::isOpen() const {
  std::lock_guard lock(mutex_);
  return open_;
}

IoResult FakeTransport::write(std::span<const std::uint8_t> bytes) {
  Responder responder;
  {
    std::lock_guard lock(mutex_);
    if (!open_) return {0, TransportError::kNotOpen};
    if (unplugged_) return {0, TransportError::kDisconnected};
    if (nextWriteError_ != TransportError::kNone) {
      const TransportError e = nextWriteError_;
      nextWriteError_ = TransportError::kNone;
      setErrorLocked(e, path_ + ": injected write failure");
      return {0, e};
    }
    writes_.emplace_back(bytes.begin(), bytes.end());
    responder = responder_;
  }
  if (responder) responder(*this, bytes);
  return {bytes.size(), TransportError::kNone};
}

IoResult FakeTransport::read(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  ++readCount_;
  if (!open_) return {0, TransportError::kNotOpen};
  if (nextReadError_ != TransportError::kNone) {
    const TransportError e = nextReadError_;
    nextReadError_ = TransportError::kNone;
    setErrorLocked(e, path_ + ": injected read failure");
    return {0, e};
  }
  const double deadlineS = clock_->nowS() + std::chrono::duration<double>(timeout).count();
  const auto waitUntil = [&](const auto& done) {
    while (!done() && clock_->nowS() < deadlineS) clock_->waitUntil(lock, inputArrived_, deadlineS);
  };
  if (stalledReads_ > 0) {
    --stalledReads_;
    waitUntil([&] { return !open_ || unplugged_; });
    if (unplugged_) return {0, TransportError::kDisconnected};
    return {0, open_ ? TransportError::kNone : TransportError::kNotOpen};
  }
  waitUntil([&] { return !input_.empty() || unplugged_ || !open_; });
  if (unplugged_) return {0, TransportError::kDisconnected};
  if (!open_) return {0, TransportError::kNotOpen};
  if (input_.empty() || buffer.empty()) return {0, TransportError::kNone};
  const Bytes& chunk = input_.front();
  const std::size_t n = std::min(buffer.size(), chunk.size() - frontOffset_);
  std::memcpy(buffer.data(), chunk.data() + frontOffset_, n);
  frontOffset_ += n;
  if (frontOffset_ == chunk.size()) {
    input_.pop_front();
    frontOffset_ = 0;
  }
  return {n, TransportError::kNone};
}

void FakeTransport::flushInput() {
  std::lock_guard lock(mutex_);
  ++flushCount_;
  input_.clear();
  frontOffset_ = 0;
}

TransportStatus FakeTransport::lastError() const {
  std::lock_guard lock(mutex_);
  return lastError_;
}

void FakeTransport::pushInput(std::span<const std::uint8_t> chunk) {
  if (chunk.empty()) return;
  std::lock_guard lock(mutex_);
  input_.emplace_back(chunk.begin(), chunk.end());
  inputArrived_.notify_all();
}

void FakeTransport::pushInputBytewise(std::span<const std::uint8_t> bytes) {
  std::lock_guard lock(mutex_);
  for (std::uint8_t b : bytes) input_.push_back(Bytes{b});
  inputArrived_.notify_all();
}

void FakeTransport::setResponder(Responder responder) {
  std::lock_guard lock(mutex_);
  responder_ = std::move(responder);
}

void FakeTransport::setBaudListener(std::function<void(FakeTransport&, int)> listener) {
  std::lock_guard lock(mutex_);
  baudListener_ = std::move(listener);
}

void FakeTransport::failNextOpen(TransportError error) {
  std::lock_guard lock(mutex_);
  nextOpenError_ = error;
}

void FakeTransport::failNextWrite(TransportError error) {
  std::lock_guard lock(mutex_);
  nextWriteError_ = error;
}

void FakeTransport::failNextRead(TransportError error) {
  std::lock_guard lock(mutex_);
  nextReadError_ = error;
}

void FakeTransport::stallReads(int count) {
  std::lock_guard lock(mutex_);
  stalledReads_ = count;
}

void FakeTransport::unplug() {
  std::lock_guard lock(mutex_);
  unplugged_ = true;
  setErrorLocked(TransportError::kDisconnected, path_ + ": unplugged");
  inputArrived_.notify_all();
}

FakeTransport::Bytes FakeTransport::written() const {
  std::lock_guard lock(mutex_);
  Bytes all;
  for (const Bytes& w : writes_) all.insert(all.end(), w.begin(), w.end());
  return all;
}

std::vector<FakeTransport::Bytes> FakeTransport::writes() const {
  std::lock_guard lock(mutex_);
  return writes_;
}

void FakeTransport::clearWritten() {
  std::lock_guard lock(mutex_);
  writes_.clear();
}

std::size_t FakeTransport::pendingInput() const {
  std::lock_guard lock(mutex_);
  std::size_t n = 0;
  for (const Bytes& c : input_) n += c.size();
  return n - frontOffset_;
}

int FakeTransport::flushCount() const {
  std::lock_guard lock(mutex_);
  return flushCount_;
}

int FakeTransport::readCount() const {
  std::lock_guard lock(mutex_);
  return readCount_;
}

int FakeTransport::openCount() const {
  std::lock_guard lock(mutex_);
  return openCount_;
}

}  // namespace ballcloth::device
