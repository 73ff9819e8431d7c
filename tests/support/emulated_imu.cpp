#include "tests/support/emulated_imu.h"

#include <algorithm>
#include <cstring>

namespace ballcloth::device {
namespace {

// The sensor skips what it missed after a longer stall (WitmotionImuSim does the same).
constexpr double kMaxCatchUpS = 1.0;

}  // namespace

EmulatedImu::EmulatedImu(std::string path, WitmotionImuSim sensor, int deviceBaud,
                         PresentTicks presentTicks, std::shared_ptr<Clock> clock)
    : path_(std::move(path)),
      presentTicks_(std::move(presentTicks)),
      clock_(std::move(clock)),
      sensor_(std::move(sensor)),
      lastS_(clock_->nowS()) {
  sensor_.setBaud(deviceBaud);
}

TransportStatus EmulatedImu::open(int baud) {
  std::lock_guard lock(mutex_);
  if (baud <= 0) return {TransportError::kBadSettings, path_ + ": baud must be positive"};
  open_ = true;
  baud_ = baud;
  pending_.clear();
  frontOffset_ = 0;
  lastS_ = clock_->nowS();  // what the sensor sent while the port was closed is lost
  return {};
}

TransportStatus EmulatedImu::setBaud(int baud) {
  std::lock_guard lock(mutex_);
  if (!open_) return {TransportError::kNotOpen, path_ + " is not open"};
  if (baud <= 0) return {TransportError::kBadSettings, path_ + ": baud must be positive"};
  baud_ = baud;
  return {};
}

int EmulatedImu::baud() const {
  std::lock_guard lock(mutex_);
  return baud_;
}

void EmulatedImu::close() {
  std::lock_guard lock(mutex_);
  open_ = false;
  closed_.notify_all();
}

bool EmulatedImu::isOpen() const {
  std::lock_guard lock(mutex_);
  return open_;
}

IoResult EmulatedImu::write(std::span<const std::uint8_t> bytes) {
  std::lock_guard lock(mutex_);
  if (!open_) return {0, TransportError::kNotOpen};
  catchUpLocked();  // a command acts from now on, not on sets already due
  if (baud_ == sensor_.baud()) sensor_.feed(bytes);
  return {bytes.size(), TransportError::kNone};
}

void EmulatedImu::catchUpLocked() {
  const double now = clock_->nowS();
  double dtS = now - lastS_;
  lastS_ = now;
  if (dtS > kMaxCatchUpS) dtS = kMaxCatchUpS;
  const std::array<std::int32_t, 2> ticks = presentTicks_ ? presentTicks_()
                                                          : std::array<std::int32_t, 2>{2048, 2048};
  // One set per chunk, so a FaultInjectingTransport in front hits whole sets.
  while (dtS > 0.0) {
    const double step = std::min(dtS, std::max(sensor_.timeToNextFrameS(), 1e-9));
    sent_.clear();
    sensor_.advance(step, ticks, sent_);
    dtS -= step;
    if (sent_.empty()) continue;
    if (baud_ != sensor_.baud()) {
      for (auto& b : sent_) b = static_cast<std::uint8_t>(noise_());
    }
    pending_.push_back(sent_);
  }
}

IoResult EmulatedImu::read(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) {
  const double deadlineS = clock_->nowS() + std::chrono::duration<double>(timeout).count();
  std::unique_lock lock(mutex_);
  while (true) {
    if (!open_) return {0, TransportError::kNotOpen};
    catchUpLocked();
    if (!pending_.empty()) break;
    const double now = clock_->nowS();
    if (now >= deadlineS) return {0, TransportError::kNone};
    // At least a microsecond on: a set due a rounding error from now must not spin the loop.
    clock_->waitUntil(lock, closed_,
                      std::min(deadlineS, now + std::max(sensor_.timeToNextFrameS(), 1e-6)));
  }
  const auto& chunk = pending_.front();
  const std::size_t n = std::min(buffer.size(), chunk.size() - frontOffset_);
  std::memcpy(buffer.data(), chunk.data() + frontOffset_, n);
  frontOffset_ += n;
  if (frontOffset_ == chunk.size()) {
    pending_.erase(pending_.begin());
    frontOffset_ = 0;
  }
  return {n, TransportError::kNone};
}

void EmulatedImu::flushInput() {
  std::lock_guard lock(mutex_);
  catchUpLocked();  // the sets sent up to now are what a flush discards
  pending_.clear();
  frontOffset_ = 0;
}

TransportStatus EmulatedImu::lastError() const { return {}; }

std::uint64_t EmulatedImu::frameSetsSent() const {
  std::lock_guard lock(mutex_);
  return sensor_.stats().frameSets;
}

int EmulatedImu::deviceBaud() const {
  std::lock_guard lock(mutex_);
  return sensor_.baud();
}

ImuSimStats EmulatedImu::sensorStats() const {
  std::lock_guard lock(mutex_);
  return sensor_.stats();
}

double EmulatedImu::rateHz() const {
  std::lock_guard lock(mutex_);
  return sensor_.rateHz();
}

}  // namespace ballcloth::device
