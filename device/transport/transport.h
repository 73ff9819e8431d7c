// The byte Transport seam: moves bytes to and from one serial link and nothing else. Framing and
// parsing live in separate pure classes (device/dynamixel, device/witmotion), so protocol code
// never knows whether it talks to a real port (SerialPortTransport, libserialport), a
// pseudo-terminal (PtyTransport, POSIX termios; libserialport cannot open ptys, see
// docs/hardware.md section 2) or the in-memory FakeTransport of the unit tests.
//
// Threading: one thread may read while another writes (the OS allows it on a file descriptor and
// the fake locks); open(), setBaud() and close() must not race with read() or write().
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace ballcloth::device {

enum class TransportError {
  kNone,
  kNotFound,          // the path does not exist (unplugged, wrong name)
  kPermissionDenied,  // no read/write permission (dialout group, udev rule)
  kBusy,              // another program holds the port (exclusive lock)
  kNotSerialDevice,   // the path exists but is not a serial port / terminal
  kBadSettings,       // unsupported baud rate or line settings
  kNotOpen,           // read/write on a closed transport
  kDisconnected,      // the device went away while open (USB unplug, pty master closed)
  kIo,                // any other operating-system error, or a write that does not drain
};

// Short, stable name of an error code ("busy", "not found", ...), for logs and tests.
const char* toString(TransportError error);

// Outcome of open/setBaud and the sticky error state. message is for a person: it says what
// happened, on which path, and what to do about it.
struct TransportStatus {
  TransportError error = TransportError::kNone;
  std::string message;
  bool ok() const { return error == TransportError::kNone; }
};

// Outcome of one read or write. A read that times out is ok() with bytes == 0.
struct IoResult {
  std::size_t bytes = 0;
  TransportError error = TransportError::kNone;
  bool ok() const { return error == TransportError::kNone; }
};

class Transport {
 public:
  virtual ~Transport() = default;

  // The path this transport was made for, as given (a symlink stays a symlink).
  virtual std::string path() const = 0;

  // Opens the link at baud, 8 data bits, no parity, 1 stop bit, no flow control, raw, with an
  // exclusive lock. Clears the sticky error on success.
  virtual TransportStatus open(int baud) = 0;
  // Changes the baud rate of an open link (WitMotion baud auto-detection).
  virtual TransportStatus setBaud(int baud) = 0;
  virtual int baud() const = 0;
  virtual void close() = 0;
  virtual bool isOpen() const = 0;

  // Writes all of bytes; fails with kIo when the device does not accept them within about 1 s.
  virtual IoResult write(std::span<const std::uint8_t> bytes) = 0;
  // Waits up to timeout for input and returns as soon as at least one byte has arrived (never more
  // than buffer.size()). bytes == 0 with ok() means the timeout expired.
  virtual IoResult read(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) = 0;
  // Discards input received but not yet read (done before each Dynamixel request).
  virtual void flushInput() = 0;

  // The first error since open(), kept until the next successful open(); kNone while healthy.
  virtual TransportStatus lastError() const = 0;
  // File descriptor for an event loop, or -1 when there is none (fake).
  virtual int nativeHandle() const { return -1; }
};

}  // namespace ballcloth::device
