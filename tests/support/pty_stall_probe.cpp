#include "tests/support/pty_stall_probe.h"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>

#include "device/common/thread_priority.h"

namespace ballcloth::testing {
namespace {

double nowS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

constexpr int kPeriodMs = 10;

}  // namespace

PtyStallProbe::PtyStallProbe() {
  if (::openpty(&master_, &slave_, nullptr, nullptr, nullptr) != 0) {
    error_ = std::string("openpty: ") + std::strerror(errno);
    return;
  }
  termios t{};
  ::tcgetattr(slave_, &t);
  ::cfmakeraw(&t);
  ::tcsetattr(slave_, TCSANOW, &t);
  thread_ = std::thread([this] { run(); });
}

PtyStallProbe::~PtyStallProbe() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  if (master_ >= 0) ::close(master_);
  if (slave_ >= 0) ::close(slave_);
}

void PtyStallProbe::run() {
  realtime_ = device::raiseToRealtimePriority(10);
  while (!stop_) {
    const std::uint8_t byte = 0x55;
    {
      std::lock_guard lock(mutex_);
      sentAtS_ = nowS();
    }
    if (::write(master_, &byte, 1) != 1) return;
    // Wait for it in short steps, so a stop is seen while a byte is held.
    while (!stop_) {
      pollfd p{slave_, POLLIN, 0};
      if (::poll(&p, 1, 50) > 0) {
        std::uint8_t in[64];
        if (::read(slave_, in, sizeof in) > 0) break;
      }
    }
    {
      std::lock_guard lock(mutex_);
      longestS_ = std::max(longestS_, nowS() - sentAtS_);
      sentAtS_ = -1.0;
    }
    ++probes_;
    std::this_thread::sleep_for(std::chrono::milliseconds(kPeriodMs));
  }
}

double PtyStallProbe::longestDelayS() const {
  std::lock_guard lock(mutex_);
  return sentAtS_ >= 0.0 ? std::max(longestS_, nowS() - sentAtS_) : longestS_;
}

std::optional<std::string> PtyStallProbe::explainLoss(double limitS) const {
  const double heldS = longestDelayS();
  if (heldS < limitS) return std::nullopt;
  char text[320];
  std::snprintf(text, sizeof text,
                "the machine held pseudo-terminal bytes for %.0f ms (a probe pty beside the "
                "bench's, %ld probes%s), longer than the link's limit of %.0f ms: the lost link is "
                "the machine's, not the hand's",
                heldS * 1000.0, probes(), realtime_ ? ", at real-time priority" : "",
                limitS * 1000.0);
  return std::string(text);
}

}  // namespace ballcloth::testing
