// SerialHand's IMU thread (serial_hand.h): reads the link, turns frame sets into samples and
// watches for silence.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <span>
#include <thread>
#include <vector>

#include "device/hand/serial_hand.h"
#include "device/hand/serial_imu_link.h"

namespace ballcloth::device {
namespace {

constexpr std::size_t kMaxQueuedSamples = 200000;  // about 15 min at 200 Hz undrained
constexpr auto kImuReadTimeout = std::chrono::milliseconds(5);
constexpr double kMinSampleSpacingS = 1e-4;

}  // namespace

// The IMU's output interval, measured over the last second's sets (not their count, so that it is
// right from the second set on); 0 while unknown. mutex_ held.
double SerialHand::sampleIntervalS() const {
  const std::size_t n = recentSampleS_.size();
  return n >= 2 ? (recentSampleS_.back() - recentSampleS_.front()) / double(n - 1) : 0.0;
}

void SerialHand::imuLoop() {
  std::array<std::uint8_t, 512> buf{};
  std::vector<wit::Frame> frames;
  std::vector<ImuFrameSet> sets;
  double lastFrameS = timeS();
  double nextAttemptS = 0.0;
  while (!stop_) {
    const double now = timeS();
    if (!imu_->isOpen()) {
      if (now < nextAttemptS) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        continue;
      }
      int baud = 0;
      const std::string e = imu_->open(imuBaud_.load(), &baud);
      nextAttemptS = timeS() + options_.reconnectIntervalS;
      if (!e.empty()) continue;
      lastFrameS = timeS();
      std::lock_guard lock(mutex_);
      // A lost link stays reported lost until frames flow again: an open port proves nothing.
      if (status_.imuLink != LinkState::kLost) status_.imuLink = LinkState::kConnecting;
      continue;
    }
    const IoResult r = imu_->transport().read(buf, kImuReadTimeout);
    const double t = timeS();
    if (!r.ok()) {
      const std::string why = imu_->transport().lastError().message;
      imu_->close();
      std::lock_guard lock(mutex_);
      noteLoss(status_.imuLink, portMessage("IMU", options_.ports.imuPort, why), t);
      continue;
    }
    frames.clear();
    imu_->parser().feed(std::span<const std::uint8_t>(buf.data(), r.bytes), frames);
    sets.clear();
    for (const wit::Frame& frame : frames) {
      if (auto set = imu_->assembler().add(frame)) sets.push_back(*set);
    }
    if (!frames.empty()) lastFrameS = t;
    std::lock_guard lock(mutex_);
    const double interval = sampleIntervalS();
    for (std::size_t k = 0; k < sets.size(); ++k) {
      // Sets that arrive together (the reader was late) were sent an interval apart: date them so,
      // and never at or before the previous sample, so time stays strictly increasing.
      const double tS =
          std::max(t - double(sets.size() - 1 - k) * interval, lastSampleS_ + kMinSampleSpacingS);
      Sample s;
      s.tS = tS;
      s.zCmdMm = lastCmdMm_;
      s.zMm = lastPresentMm_;
      s.gyroDps = sets[k].gyroDps;
      s.accG = sets[k].accG;
      s.anglesDeg = sets[k].anglesDeg;
      s.hasImu = true;
      if (queue_.size() < kMaxQueuedSamples) queue_.push_back(s);
      safety_.noteImuSample(t);
      lastSampleS_ = tS;
      recentSampleS_.push_back(tS);
      while (!recentSampleS_.empty() && recentSampleS_.front() < tS - 1.0)
        recentSampleS_.pop_front();
      if (status_.imuLink != LinkState::kUp) status_.imuLink = LinkState::kUp;
    }
    status_.droppedFrames = imu_->dropped();
    // A sensor that sends frames in bursts at a low rate gets 2.5 periods before it counts as lost.
    const double timeout = std::max(options_.imuTimeoutS, 2.5 * interval);
    if (t - lastFrameS > timeout && status_.imuLink != LinkState::kLost) {
      noteLoss(status_.imuLink,
               portMessage("IMU", options_.ports.imuPort,
                           "no frames for " + std::to_string(int((t - lastFrameS) * 1000)) + " ms"),
               t);
      imu_->close();
    }
  }
}

}  // namespace ballcloth::device
