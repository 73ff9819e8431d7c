#include "device/run/gyro_noise_meter.h"

#include <algorithm>
#include <cmath>

namespace ballcloth::device {

namespace {

// median|d| of a normal d of unit variance, and the variance the third difference makes of it.
constexpr double kMedianOfAbsNormal = 0.6744897501960817;
constexpr double kThirdDifferenceVariance = 20.0;
constexpr double kIntervalTolerance = 0.1;
constexpr double kOutlierCut = 5.0;  // in standard deviations of d, as the median gives it

double median(std::vector<double> v) {
  const auto middle = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), middle, v.end());
  return *middle;
}

template <typename T>
void pushRing(std::vector<T>& ring, std::size_t& next, const T& value, std::size_t capacity) {
  if (ring.size() < capacity) {
    ring.push_back(value);
  } else {
    ring[next] = value;
  }
  next = (next + 1) % capacity;
}

}  // namespace

double GyroNoise::rotationSigmaDeg(double durationS) const {
  if (!known() || !(durationS > 0.0)) return 0.0;
  const double variance = sigmaDps * sigmaDps + kGyroResolutionDps * kGyroResolutionDps / 12.0;
  return std::sqrt(variance * durationS * sampleIntervalS);
}

void GyroNoiseMeter::add(double tS, const Eigen::Vector3d& gyroDps) {
  if (!std::isfinite(tS) || !gyroDps.allFinite()) return;
  if (!chain_.empty()) {
    const double dt = tS - chain_.back().tS;
    if (!(dt > 0.0)) return;
    pushRing(intervals_, nextInterval_, dt, static_cast<std::size_t>(kKeptDifferences));
    const double first = chain_.size() >= 2 ? chain_[1].tS - chain_[0].tS : dt;
    if (std::abs(dt - first) > kIntervalTolerance * first)
      chain_.erase(chain_.begin(), chain_.end() - 1);
  }
  chain_.push_back({tS, gyroDps});
  if (chain_.size() < 4) return;
  const Eigen::Vector3d d =
      chain_[3].gyroDps - 3.0 * chain_[2].gyroDps + 3.0 * chain_[1].gyroDps - chain_[0].gyroDps;
  const std::size_t at = next_;
  for (int axis = 0; axis < 3; ++axis) {
    std::size_t slot = at;
    pushRing(differences_[axis], slot, std::abs(d[axis]),
             static_cast<std::size_t>(kKeptDifferences));
  }
  next_ = (at + 1) % static_cast<std::size_t>(kKeptDifferences);
  chain_.erase(chain_.begin());
}

GyroNoise GyroNoiseMeter::noise() const {
  GyroNoise n;
  if (differences_[0].size() < static_cast<std::size_t>(kMinDifferences)) return n;
  double variance = 0.0;
  for (const std::vector<double>& axis : differences_) {
    // The median sets the scale and the cut; the variance comes from the differences within it,
    // so a rounding error that is far from normal (uniform) still counts at its own variance.
    const double cut = kOutlierCut * median(axis) / kMedianOfAbsNormal;
    double sum = 0.0;
    long count = 0;
    for (double d : axis) {
      if (d > cut) continue;
      sum += d * d;
      ++count;
    }
    if (count > 0) variance += sum / static_cast<double>(count) / kThirdDifferenceVariance;
  }
  n.sigmaDps = std::sqrt(variance / 3.0);
  n.sampleIntervalS = median(intervals_);
  return n;
}

}  // namespace ballcloth::device
