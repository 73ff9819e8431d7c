#include "device/transport/serial_port_transport.h"

#include <libserialport.h>
#include <linux/serial.h>
#include <sys/file.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "device/transport/open_failure.h"
#include "device/transport/open_transport.h"

namespace ballcloth::device {
namespace {

constexpr unsigned kWriteTimeoutMs = 1000;

// libserialport reports OS failures through sp_last_error_code(); anything else is a usage error.
int lastErrno(sp_return r) { return r == SP_ERR_FAIL ? sp_last_error_code() : EINVAL; }

bool gone(const std::string& path) { return ::access(path.c_str(), F_OK) != 0; }

}  // namespace

struct SerialPortTransport::Port {
  sp_port* port = nullptr;
  int fd = -1;
  ~Port() {
    if (port == nullptr) return;
    if (fd >= 0) ::flock(fd, LOCK_UN);
    sp_close(port);
    sp_free_port(port);
  }
};

SerialPortTransport::SerialPortTransport(std::string path) : path_(std::move(path)) {}

SerialPortTransport::~SerialPortTransport() = default;

std::string SerialPortTransport::path() const { return path_; }

TransportError SerialPortTransport::fail(TransportError error, const std::string& what) {
  std::lock_guard lock(errorMutex_);
  if (lastError_.ok()) lastError_ = {error, what};
  return error;
}

TransportStatus SerialPortTransport::open(int baud) {
  close();
  if (baud <= 0) return {TransportError::kBadSettings, "unsupported baud rate for " + path_};
  if (TransportStatus pre = checkPortPath(path_); !pre.ok()) return pre;
  if (isPseudoTerminal(path_)) {  // lookup or modem-control ioctls would fail (docs/hardware.md)
    return {TransportError::kNotSerialDevice,
            path_ +
                " is a pseudo-terminal, which libserialport cannot open: open it with "
                "makeTransport(), which picks the pty transport"};
  }
  auto port = std::make_unique<Port>();
  if (sp_get_port_by_name(path_.c_str(), &port->port) != SP_OK) {
    port->port = nullptr;
    return openFailure(path_, ENOTTY);  // exists, but libserialport does not see a serial port
  }
  if (const sp_return r = sp_open(port->port, SP_MODE_READ_WRITE); r != SP_OK) {
    const int err = lastErrno(r);
    sp_free_port(port->port);
    port->port = nullptr;
    return openFailure(path_, err);
  }
  sp_get_port_handle(port->port, &port->fd);
  // libserialport's TIOCEXCL does not stop root; the flock is the lock other ballcloths honour.
  if (port->fd >= 0 && ::flock(port->fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno == EWOULDBLOCK ? EBUSY : errno;
    port->fd = -1;  // not ours to unlock
    return openFailure(path_, err);
  }
  if (sp_set_baudrate(port->port, baud) != SP_OK) {
    return {TransportError::kBadSettings,
            path_ + " does not support " + std::to_string(baud) + " baud"};
  }
  if (sp_set_bits(port->port, 8) != SP_OK || sp_set_parity(port->port, SP_PARITY_NONE) != SP_OK ||
      sp_set_stopbits(port->port, 1) != SP_OK ||
      sp_set_flowcontrol(port->port, SP_FLOWCONTROL_NONE) != SP_OK) {
    return {TransportError::kBadSettings, "cannot set 8N1 without flow control on " + path_};
  }
  // USB-serial adapters (FTDI in the U2D2) hold received bytes up to 16 ms by default; a
  // request/reply bus wants them at once. Best effort: not every driver supports it.
  if (port->fd >= 0) {
    serial_struct ss{};
    if (::ioctl(port->fd, TIOCGSERIAL, &ss) == 0) {
      ss.flags |= ASYNC_LOW_LATENCY;
      ::ioctl(port->fd, TIOCSSERIAL, &ss);
    }
  }
  port_ = std::move(port);
  baud_ = baud;
  {
    std::lock_guard lock(errorMutex_);
    lastError_ = {};
  }
  return {};
}

TransportStatus SerialPortTransport::setBaud(int baud) {
  if (!port_) return {TransportError::kNotOpen, path_ + " is not open"};
  if (baud <= 0 || sp_set_baudrate(port_->port, baud) != SP_OK) {
    return {TransportError::kBadSettings,
            path_ + " does not support " + std::to_string(baud) + " baud"};
  }
  baud_ = baud;
  return {};
}

int SerialPortTransport::baud() const { return baud_; }

void SerialPortTransport::close() { port_.reset(); }

bool SerialPortTransport::isOpen() const { return port_ != nullptr; }

IoResult SerialPortTransport::write(std::span<const std::uint8_t> bytes) {
  if (!port_) return {0, TransportError::kNotOpen};
  const sp_return r = sp_blocking_write(port_->port, bytes.data(), bytes.size(), kWriteTimeoutMs);
  if (r < 0) {
    const int err = lastErrno(r);
    if (err == EIO || err == ENXIO || err == ENODEV || gone(path_)) {
      return {0, fail(TransportError::kDisconnected, disconnectedMessage(path_))};
    }
    return {0, fail(TransportError::kIo, "write to " + path_ + " failed: " + std::strerror(err))};
  }
  const auto n = static_cast<std::size_t>(r);
  if (n < bytes.size()) {
    return {n, fail(TransportError::kIo, "write to " + path_ + " timed out")};
  }
  return {n, TransportError::kNone};
}

IoResult SerialPortTransport::read(std::span<std::uint8_t> buffer,
                                   std::chrono::milliseconds timeout) {
  if (!port_) return {0, TransportError::kNotOpen};
  if (buffer.empty()) return {};
  // sp_blocking_read_next treats 0 as "wait forever"; a zero timeout is a poll.
  const sp_return r = timeout.count() <= 0
                          ? sp_nonblocking_read(port_->port, buffer.data(), buffer.size())
                          : sp_blocking_read_next(port_->port, buffer.data(), buffer.size(),
                                                  static_cast<unsigned>(timeout.count()));
  if (r < 0) {
    const int err = lastErrno(r);
    if (err == EIO || err == ENXIO || err == ENODEV || gone(path_)) {
      return {0, fail(TransportError::kDisconnected, disconnectedMessage(path_))};
    }
    return {0, fail(TransportError::kIo, "read from " + path_ + " failed: " + std::strerror(err))};
  }
  // An unplugged USB adapter can read as silence; the vanished device node tells them apart.
  if (r == 0 && gone(path_)) {
    return {0, fail(TransportError::kDisconnected, disconnectedMessage(path_))};
  }
  return {static_cast<std::size_t>(r), TransportError::kNone};
}

void SerialPortTransport::flushInput() {
  if (port_) sp_flush(port_->port, SP_BUF_INPUT);
}

TransportStatus SerialPortTransport::lastError() const {
  std::lock_guard lock(errorMutex_);
  return lastError_;
}

int SerialPortTransport::nativeHandle() const { return port_ ? port_->fd : -1; }

}  // namespace ballcloth::device
