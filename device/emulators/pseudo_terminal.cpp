#include "device/emulators/pseudo_terminal.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "device/transport/termios_speed.h"

namespace ballcloth::device {
namespace {

std::string errnoText(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

// How long write() waits for a client that is slow to read before it drops output.
constexpr int kWriteStallMs = 50;

// Raw 8N1: the simulator speaks binary protocols, so no echo, no CR/LF mapping, no signals.
bool makeRaw(int fd, std::string* error) {
  termios t{};
  if (tcgetattr(fd, &t) != 0) {
    *error = errnoText("tcgetattr on the pseudo-terminal slave");
    return false;
  }
  cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cc[VMIN] = 1;
  t.c_cc[VTIME] = 0;
  if (tcsetattr(fd, TCSANOW, &t) != 0) {
    *error = errnoText("tcsetattr on the pseudo-terminal slave");
    return false;
  }
  return true;
}

bool placeLink(const std::string& linkPath, const std::string& target, std::string* error) {
  struct stat st {};
  if (lstat(linkPath.c_str(), &st) == 0) {
    if (!S_ISLNK(st.st_mode)) {
      *error = "cannot create the link " + linkPath +
               ": a file that is not a symlink is in the way; remove it or choose another path";
      return false;
    }
    if (unlink(linkPath.c_str()) != 0) {
      *error = errnoText(("cannot replace the stale link " + linkPath).c_str());
      return false;
    }
  }
  if (symlink(target.c_str(), linkPath.c_str()) != 0) {
    *error = errnoText(("cannot create the link " + linkPath).c_str());
    return false;
  }
  return true;
}

}  // namespace

std::unique_ptr<PseudoTerminal> PseudoTerminal::create(const std::string& linkPath,
                                                       std::string* error) {
  std::string ignored;
  if (error == nullptr) error = &ignored;
  if (linkPath.empty()) {
    *error = "no link path given for the pseudo-terminal";
    return nullptr;
  }
  const int master = posix_openpt(O_RDWR | O_NOCTTY);
  if (master < 0) {
    *error = errnoText("posix_openpt");
    return nullptr;
  }
  auto fail = [&](std::string message) {
    *error = std::move(message);
    close(master);
    return nullptr;
  };
  if (grantpt(master) != 0) return fail(errnoText("grantpt"));
  if (unlockpt(master) != 0) return fail(errnoText("unlockpt"));
  char name[128];
  if (ptsname_r(master, name, sizeof name) != 0) return fail(errnoText("ptsname_r"));
  const int flags = fcntl(master, F_GETFL);
  if (flags < 0 || fcntl(master, F_SETFL, flags | O_NONBLOCK) != 0) {
    return fail(errnoText("fcntl O_NONBLOCK on the pseudo-terminal master"));
  }
  // Set raw mode through a short-lived slave descriptor; the settings stay with the pair after it
  // is closed, so every later client finds a raw line.
  const int slave = open(name, O_RDWR | O_NOCTTY);
  if (slave < 0) return fail(errnoText("open pseudo-terminal slave"));
  std::string message;
  const bool raw = makeRaw(slave, &message);
  close(slave);
  if (!raw) return fail(message);
  if (!placeLink(linkPath, name, &message)) return fail(message);
  return std::unique_ptr<PseudoTerminal>(new PseudoTerminal(master, name, linkPath));
}

PseudoTerminal::PseudoTerminal(int master, std::string slavePath, std::string linkPath)
    : master_(master), slavePath_(std::move(slavePath)), linkPath_(std::move(linkPath)) {}

PseudoTerminal::~PseudoTerminal() {
  // Only remove the link if it is still ours: a second simulator may have taken the path over.
  char target[256];
  const ssize_t n = readlink(linkPath_.c_str(), target, sizeof target - 1);
  if (n > 0 && std::string(target, static_cast<std::size_t>(n)) == slavePath_) {
    unlink(linkPath_.c_str());
  }
  close(master_);
}

int PseudoTerminal::clientBaud() const {
  termios tio{};
  if (::tcgetattr(master_, &tio) != 0) return 0;
  return baudFromTermiosSpeed(::cfgetospeed(&tio));
}

bool PseudoTerminal::clientConnected() const {
  pollfd p{master_, POLLOUT, 0};
  if (poll(&p, 1, 0) < 0) return false;
  return (p.revents & POLLHUP) == 0;
}

int PseudoTerminal::lineBaud() const {
  struct Entry {
    speed_t speed;
    int baud;
  };
  static constexpr Entry kSpeeds[] = {
      {B1200, 1200},     {B2400, 2400},     {B4800, 4800},     {B9600, 9600},
      {B19200, 19200},   {B38400, 38400},   {B57600, 57600},   {B115200, 115200},
      {B230400, 230400}, {B460800, 460800}, {B921600, 921600}, {B1000000, 1000000},
  };
  termios tio{};
  if (::tcgetattr(master_, &tio) != 0) return 0;
  const speed_t speed = ::cfgetospeed(&tio);
  for (const Entry& e : kSpeeds) {
    if (e.speed == speed) return e.baud;
  }
  return 0;
}

std::size_t PseudoTerminal::read(std::span<std::uint8_t> out, int timeoutMs) {
  if (out.empty()) return 0;
  pollfd p{master_, POLLIN, 0};
  const int r = poll(&p, 1, timeoutMs);
  if (r <= 0) return 0;
  if ((p.revents & POLLIN) == 0) {
    // POLLHUP with nothing to read: no client. poll() returns at once in that state, so wait here
    // instead of letting the caller spin.
    std::this_thread::sleep_for(std::chrono::milliseconds(timeoutMs));
    return 0;
  }
  const ssize_t n = ::read(master_, out.data(), out.size());
  return n > 0 ? static_cast<std::size_t>(n) : 0;
}

bool PseudoTerminal::write(std::span<const std::uint8_t> bytes) {
  if (!clientConnected()) return false;
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(master_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno != EAGAIN) return false;
    pollfd p{master_, POLLOUT, 0};
    if (poll(&p, 1, kWriteStallMs) <= 0 || (p.revents & POLLHUP) != 0) return false;
  }
  return true;
}

}  // namespace ballcloth::device
