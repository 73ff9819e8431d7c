// FakeTransport: an in-memory Transport for unit tests. Input is scripted as chunks (a read returns
// at most one chunk, so tests control how a stream is split), output is captured per write call,
// and errors, stalls and unplugging can be injected. A responder hook lets a test play the device:
// it is called after every write with the bytes written and may queue a reply. Thread-safe: another
// thread may push input while a read waits for it.
//
// Time: a read's timeout runs on the Clock given (the steady clock by default), so with a
// ManualClock a silent line answers "nothing came" only once the test's time has passed the
// timeout, exactly, however slow the machine.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "device/common/clock.h"
#include "device/transport/transport.h"

namespace ballcloth::device {

class FakeTransport final : public Transport {
 public:
  using Bytes = std::vector<std::uint8_t>;
  // Called (without the fake's lock held) after each successful write.
  using Responder = std::function<void(FakeTransport& self, std::span<const std::uint8_t> written)>;

  explicit FakeTransport(std::string path = "fake", std::shared_ptr<Clock> clock = steadyClock());

  std::string path() const override;
  TransportStatus open(int baud) override;
  TransportStatus setBaud(int baud) override;
  int baud() const override;
  void close() override;
  bool isOpen() const override;
  IoResult write(std::span<const std::uint8_t> bytes) override;
  IoResult read(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) override;
  void flushInput() override;
  TransportStatus lastError() const override;

  // --- Scripting -------------------------------------------------------------------------------
  // Queues one chunk of input (ignored when empty).
  void pushInput(std::span<const std::uint8_t> chunk);
  // Queues input one byte per chunk.
  void pushInputBytewise(std::span<const std::uint8_t> bytes);
  void setResponder(Responder responder);
  // Called when setBaud() or open() sets a rate; lets a test emit data only at the "right" baud.
  void setBaudListener(std::function<void(FakeTransport& self, int baud)> listener);

  // --- Injection -------------------------------------------------------------------------------
  // The next open() fails with error (and a message naming it).
  void failNextOpen(TransportError error);
  // The next write() fails with error; the sticky error is set.
  void failNextWrite(TransportError error);
  // The next read() fails with error; the sticky error is set.
  void failNextRead(TransportError error);
  // The next count reads behave as if the line were silent: they wait for their timeout and return
  // nothing, even when input is queued (the input stays queued).
  void stallReads(int count);
  // Unplugs the device: every later read/write fails with kDisconnected until open() succeeds.
  void unplug();

  // --- Inspection ------------------------------------------------------------------------------
  // All bytes written since construction or clearWritten(), concatenated, and per write() call.
  Bytes written() const;
  std::vector<Bytes> writes() const;
  void clearWritten();
  std::size_t pendingInput() const;
  int flushCount() const;
  int openCount() const;
  int readCount() const;  // read() calls, including ones that timed out

 private:
  void setErrorLocked(TransportError error, std::string message);

  const std::shared_ptr<Clock> clock_;
  mutable std::mutex mutex_;
  std::condition_variable inputArrived_;
  std::string path_;
  bool open_ = false;
  bool unplugged_ = false;
  int baud_ = 0;
  std::deque<Bytes> input_;
  std::size_t frontOffset_ = 0;  // bytes of input_.front() already read
  std::vector<Bytes> writes_;
  TransportStatus lastError_;
  TransportError nextOpenError_ = TransportError::kNone;
  TransportError nextWriteError_ = TransportError::kNone;
  TransportError nextReadError_ = TransportError::kNone;
  int stalledReads_ = 0;
  int flushCount_ = 0;
  int openCount_ = 0;
  int readCount_ = 0;
  Responder responder_;
  std::function<void(FakeTransport&, int)> baudListener_;
};

}  // namespace ballcloth::device
