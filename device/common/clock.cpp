#include "device/common/clock.h"

#include <chrono>
#include <cmath>

namespace ballcloth::device {

std::chrono::milliseconds Clock::msUntil(double deadlineS) const {
  const double leftMs = (deadlineS - nowS()) * 1000.0 - 1e-3;
  if (!(leftMs > 0.0)) return std::chrono::milliseconds(0);
  return std::chrono::milliseconds(static_cast<long>(std::ceil(leftMs)));
}

double SteadyClock::nowS() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void SteadyClock::waitUntil(std::unique_lock<std::mutex>& lock, std::condition_variable& cv,
                            double deadlineS) {
  const auto deadline = std::chrono::steady_clock::time_point(
      std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(deadlineS)));
  cv.wait_until(lock, deadline);
}

std::shared_ptr<Clock> steadyClock() {
  static const auto clock = std::make_shared<SteadyClock>();
  return clock;
}

}  // namespace ballcloth::device
