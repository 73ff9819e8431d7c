// SerialHand's IMU thread (serial_hand.h): reads the link, turns frame sets into samples and
// watches for silence.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <span>
#include <vector>

#include "device/common/thread_priority.h"
#include "device/hand/serial_hand.h"
#include "device/hand/serial_imu_link.h"

namespace ballcloth::device {
namespace {

constexpr auto kImuReadTimeout = std::chrono::milliseconds(5);
// Silence after which the link shows as in doubt (kConnecting), well before it counts as lost.
constexpr double kImuDoubtS = 0.15;

}  // namespace

void SerialHand::imuLoop() {
  raiseToRealtimePriority(options_.realtimePriority);  // best effort: see thread_priority.h
  std::array<std::uint8_t, 512> buf{};
  std::vector<wit::Frame> frames;
  std::vector<ImuFrameSet> sets;
  double lastFrameS = timeS();
  double nextAttemptS = 0.0;
  while (!stop_) {
    if (!imu_->isOpen()) {
      if (beforeHandTime(nextAttemptS)) {
        std::unique_lock lock(mutex_);
        if (!stop_) waitUntilHandTime(lock, imuWake_, nextAttemptS);
        continue;
      }
      int baud = 0;
      const bool opened = imu_->open(imuBaud_.load(), &baud).ok();
      nextAttemptS = timeS() + options_.reconnectIntervalS;
      if (!opened) continue;
      lastFrameS = timeS();
      std::lock_guard lock(mutex_);
      sampleClock_.reset();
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
      noteLoss(status_.imuLink, portMessage(HandLink::kImu, options_.ports.imuPort, why));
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
    // The IMU's output interval over the last second's sets; 0 while unknown.
    const double interval = sampleRate_.intervalS();
    for (std::size_t k = 0; k < sets.size(); ++k) {
      // Late sets, and sets that arrive together, are dated on the sensor's clock
      // (imu_sample_clock.h), so each one's gyro rate is integrated over its own period.
      const double tS = sampleClock_.date(t);
      Sample s;
      s.tS = tS;
      s.zCmdMm = lastCmdMm_;
      s.zMm = lastPresentMm_;
      s.gyroDps = sets[k].gyroDps;
      s.accG = sets[k].accG;
      s.anglesDeg = sets[k].anglesDeg;
      s.hasImu = true;
      if (!options_.imuCorrection.isIdentity()) applyImuCorrection(options_.imuCorrection, s);
      queue_.push(s);
      safety_.noteImuSample(t);
      sampleRate_.note(tS);
      if (status_.imuLink != LinkState::kUp) {
        status_.imuLink = LinkState::kUp;
        if (status_.message == doubtMessage(imuPortName())) status_.message.clear();
      }
    }
    status_.droppedFrames = imu_->dropped();
    // A sensor that sends frames in bursts at a low rate gets 2.5 periods before it counts as lost.
    const double timeout = std::max(options_.imuTimeoutS, 2.5 * interval);
    if (t - lastFrameS > kImuDoubtS && status_.imuLink == LinkState::kUp) {
      // In doubt, torque on: frames held up in the kernel arrive late but whole.
      status_.imuLink = LinkState::kConnecting;
      status_.message = doubtMessage(imuPortName());
    }
    if (t - lastFrameS > timeout && status_.imuLink != LinkState::kLost) {
      noteLoss(status_.imuLink,
               portMessage(HandLink::kImu, options_.ports.imuPort,
                           "no frames for " + std::to_string(int((t - lastFrameS) * 1000)) +
                               " ms (limit " + std::to_string(int(timeout * 1000)) + " ms)"));
      imu_->close();
    }
  }
}

}  // namespace ballcloth::device
