// PtyTransport: a Transport over a POSIX terminal file descriptor (termios), for Linux
// pseudo-terminals, which libserialport cannot open (docs/hardware.md, "Serial ports"). The
// simulator and the integration tests use it; it works on any tty, but real ports go through
// SerialPortTransport so that they get libserialport's port handling.
//
// The exclusive lock is flock(LOCK_EX | LOCK_NB) plus TIOCEXCL: TIOCEXCL alone does not stop root,
// and the bench often runs as root in containers. SerialPortTransport takes the same flock, so the
// two see each other.
#pragma once

#include <mutex>

#include "device/transport/transport.h"

namespace ballcloth::device {

class PtyTransport final : public Transport {
 public:
  explicit PtyTransport(std::string path);
  ~PtyTransport() override;
  PtyTransport(const PtyTransport&) = delete;
  PtyTransport& operator=(const PtyTransport&) = delete;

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
  int nativeHandle() const override;

 private:
  TransportError fail(TransportError error, const std::string& what);

  std::string path_;
  int fd_ = -1;
  int baud_ = 0;
  mutable std::mutex errorMutex_;
  TransportStatus lastError_;
};

}  // namespace ballcloth::device
