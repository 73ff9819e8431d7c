#include "device/hand/rate_meter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ballcloth::device {

RateMeter::RateMeter(double windowS) : windowS_(windowS) {
  if (!(std::isfinite(windowS) && windowS > 0.0)) {
    throw std::invalid_argument("rate meter: the window must be positive, got " +
                                std::to_string(windowS) + " s");
  }
}

void RateMeter::note(double tS) {
  recentS_.push_back(tS);
  lastS_ = tS;
  while (!recentS_.empty() && recentS_.front() <= tS - windowS_) recentS_.pop_front();
}

void RateMeter::reset() {
  recentS_.clear();
  lastS_ = -1.0;
}

double RateMeter::rateHz(double nowS) const {
  const auto n = std::count_if(recentS_.begin(), recentS_.end(),
                               [&](double t) { return t > nowS - windowS_ && t <= nowS; });
  return static_cast<double>(n) / windowS_;
}

double RateMeter::intervalS() const {
  const std::size_t n = recentS_.size();
  return n >= 2 ? (recentS_.back() - recentS_.front()) / static_cast<double>(n - 1) : 0.0;
}

}  // namespace ballcloth::device
