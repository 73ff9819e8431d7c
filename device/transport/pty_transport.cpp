#include "device/transport/pty_transport.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/file.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "device/transport/open_failure.h"
#include "device/transport/termios_speed.h"

namespace ballcloth::device {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::chrono::milliseconds kWriteTimeout{1000};

bool speedFor(int baud, speed_t& speed) {
  const auto found = termiosSpeedFor(baud);
  if (found) speed = *found;
  return found.has_value();
}

int remainingMs(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
  return left.count() > 0 ? static_cast<int>(left.count()) : 0;
}

}  // namespace

PtyTransport::PtyTransport(std::string path) : path_(std::move(path)) {}

PtyTransport::~PtyTransport() { close(); }

std::string PtyTransport::path() const { return path_; }

TransportError PtyTransport::fail(TransportError error, const std::string& what) {
  std::lock_guard lock(errorMutex_);
  if (lastError_.ok()) lastError_ = {error, what};
  return error;
}

TransportStatus PtyTransport::open(int baud) {
  close();
  speed_t speed{};
  if (!speedFor(baud, speed)) {
    return {TransportError::kBadSettings,
            "unsupported baud rate " + std::to_string(baud) + " for " + path_};
  }
  if (TransportStatus pre = checkPortPath(path_); !pre.ok()) return pre;
  const int fd = ::open(path_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return openFailure(path_, errno);
  auto failWith = [&](int err) {
    ::close(fd);
    return openFailure(path_, err);
  };
  if (!::isatty(fd)) return failWith(ENOTTY);
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) return failWith(errno == EWOULDBLOCK ? EBUSY : errno);
  termios tio{};
  if (::tcgetattr(fd, &tio) != 0) return failWith(errno);
  ::cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~static_cast<tcflag_t>(CRTSCTS | CSTOPB | PARENB);
  tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  ::cfsetispeed(&tio, speed);
  ::cfsetospeed(&tio, speed);
  if (::tcsetattr(fd, TCSANOW, &tio) != 0) return failWith(errno);
  ::ioctl(fd, TIOCEXCL);  // keeps other non-root users out; flock above covers root
  fd_ = fd;
  baud_ = baud;
  {
    std::lock_guard lock(errorMutex_);
    lastError_ = {};
  }
  return {};
}

TransportStatus PtyTransport::setBaud(int baud) {
  if (fd_ < 0) return {TransportError::kNotOpen, path_ + " is not open"};
  speed_t speed{};
  if (!speedFor(baud, speed)) {
    return {TransportError::kBadSettings,
            "unsupported baud rate " + std::to_string(baud) + " for " + path_};
  }
  termios tio{};
  if (::tcgetattr(fd_, &tio) != 0 || ::cfsetispeed(&tio, speed) != 0 ||
      ::cfsetospeed(&tio, speed) != 0 || ::tcsetattr(fd_, TCSANOW, &tio) != 0) {
    return {TransportError::kIo, "cannot set " + std::to_string(baud) + " baud on " + path_ + ": " +
                                     std::strerror(errno)};
  }
  baud_ = baud;
  return {};
}

int PtyTransport::baud() const { return baud_; }

void PtyTransport::close() {
  if (fd_ < 0) return;
  ::ioctl(fd_, TIOCNXCL);
  ::flock(fd_, LOCK_UN);
  ::close(fd_);
  fd_ = -1;
}

bool PtyTransport::isOpen() const { return fd_ >= 0; }

IoResult PtyTransport::write(std::span<const std::uint8_t> bytes) {
  if (fd_ < 0) return {0, TransportError::kNotOpen};
  const auto deadline = Clock::now() + kWriteTimeout;
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno != EAGAIN) {
      if (errno == EIO || errno == ENXIO || errno == ENODEV) {
        return {done, fail(TransportError::kDisconnected, disconnectedMessage(path_))};
      }
      return {done,
              fail(TransportError::kIo, "write to " + path_ + " failed: " + std::strerror(errno))};
    }
    pollfd pfd{fd_, POLLOUT, 0};
    const int left = remainingMs(deadline);
    if (left == 0 || ::poll(&pfd, 1, left) == 0) {
      return {done, fail(TransportError::kIo,
                         "write to " + path_ + " timed out: the other end is not reading")};
    }
    if (pfd.revents & (POLLHUP | POLLERR | POLLNVAL)) {
      return {done, fail(TransportError::kDisconnected, disconnectedMessage(path_))};
    }
  }
  return {done, TransportError::kNone};
}

IoResult PtyTransport::read(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) {
  if (fd_ < 0) return {0, TransportError::kNotOpen};
  if (buffer.empty()) return {};
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    const ssize_t n = ::read(fd_, buffer.data(), buffer.size());
    if (n > 0) return {static_cast<std::size_t>(n), TransportError::kNone};
    if (n == 0) {
      // O_NONBLOCK makes "no data" EAGAIN, so 0 is end of file: the tty was hung up (the pty
      // master closed). Confirm with poll before calling it a disconnect.
      pollfd hup{fd_, POLLIN, 0};
      if (::poll(&hup, 1, 0) > 0 && (hup.revents & (POLLHUP | POLLERR | POLLNVAL))) {
        return {0, fail(TransportError::kDisconnected, disconnectedMessage(path_))};
      }
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno != EAGAIN) {
      // A pty slave reads EIO once the master (the simulator) has closed.
      if (errno == EIO || errno == ENXIO || errno == ENODEV) {
        return {0, fail(TransportError::kDisconnected, disconnectedMessage(path_))};
      }
      return {0,
              fail(TransportError::kIo, "read from " + path_ + " failed: " + std::strerror(errno))};
    }
    pollfd pfd{fd_, POLLIN, 0};
    const int left = remainingMs(deadline);
    if (left == 0) return {};
    const int ready = ::poll(&pfd, 1, left);
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) {
      return {0,
              fail(TransportError::kIo, "poll on " + path_ + " failed: " + std::strerror(errno))};
    }
    if (ready == 0) return {};
    if ((pfd.revents & POLLIN) == 0 && (pfd.revents & (POLLHUP | POLLERR | POLLNVAL))) {
      return {0, fail(TransportError::kDisconnected, disconnectedMessage(path_))};
    }
  }
}

void PtyTransport::flushInput() {
  if (fd_ >= 0) ::tcflush(fd_, TCIFLUSH);
}

TransportStatus PtyTransport::lastError() const {
  std::lock_guard lock(errorMutex_);
  return lastError_;
}

int PtyTransport::nativeHandle() const { return fd_; }

}  // namespace ballcloth::device
