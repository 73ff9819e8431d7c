#include "device/run/circle_schedule.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace ballcloth::device {

namespace {

constexpr long kKeptCycles = 8;

}  // namespace

CircleSchedule::CircleSchedule(const model::LinearMap& map, double R, const CircleCommand& initial)
    : inverse_(map.B.inverse() / map.k), R_(R) {
  segments_.push_back({0, 0.0, initial.fHz, initial.CMm, initial.CMm});
}

CircleSchedule::Point CircleSchedule::locate(double tS) const {
  // The last segment that started at or before t (the first one also covers t < 0).
  auto it = std::upper_bound(segments_.begin(), segments_.end(), tS,
                             [](double t, const Segment& s) { return t < s.t0; });
  const Segment& s = it == segments_.begin() ? segments_.front() : *std::prev(it);
  const double cycles = (tS - s.t0) * s.fHz;
  const double whole = std::floor(cycles + 1e-9);
  Point p;
  p.index = s.index + static_cast<long>(std::max(0.0, whole));
  p.startS = s.t0 + std::max(0.0, whole) / s.fHz;
  p.phase = std::clamp(cycles - whole, 0.0, 1.0);
  p.CMm = p.index == s.index ? s.C0 + (s.C1 - s.C0) * cycleBlend(std::clamp(cycles, 0.0, 1.0))
                             : s.C1;
  return p;
}

Eigen::Vector2d CircleSchedule::contact(const Point& p) const {
  const double th = 2.0 * std::numbers::pi * p.phase;
  return p.CMm * Eigen::Vector2d(std::cos(th), -std::sin(th));
}

Eigen::Vector2d CircleSchedule::inputAt(double tS) {
  std::lock_guard lock(mutex_);
  lastEvaluatedS_ = std::max(lastEvaluatedS_, tS);
  return inverse_ * contact(locate(tS));
}

Eigen::Vector2d CircleSchedule::referenceAt(double tS) const {
  std::lock_guard lock(mutex_);
  return contact(locate(tS));
}

CyclePosition CircleSchedule::positionAt(double tS) const {
  std::lock_guard lock(mutex_);
  const Point p = locate(tS);
  return {p.index, p.startS};
}

double CircleSchedule::meanTurnsOfCycle(long index) const {
  std::lock_guard lock(mutex_);
  const auto it = std::find_if(segments_.begin(), segments_.end(),
                               [&](const Segment& s) { return s.index == index; });
  if (it == segments_.end()) {
    // A cycle inside a segment, after its ramp: the segment's radius throughout.
    const Segment* owner = &segments_.front();
    for (const Segment& s : segments_) {
      if (s.index <= index) owner = &s;
    }
    return spinTurnsOfCircle(owner->C1, R_);
  }
  constexpr int kPoints = 64;
  double sum = 0.0;
  for (int i = 0; i < kPoints; ++i) {
    const double s = (i + 0.5) / kPoints;
    sum += spinTurnsOfCircle(it->C0 + (it->C1 - it->C0) * cycleBlend(s), R_);
  }
  return sum / kPoints;
}

bool CircleSchedule::isRampCycle(long index) const {
  std::lock_guard lock(mutex_);
  return std::any_of(segments_.begin(), segments_.end(), [&](const Segment& s) {
    return s.index == index && std::abs(s.C1 - s.C0) > 1e-9;
  });
}

long CircleSchedule::request(const CircleCommand& next) {
  std::lock_guard lock(mutex_);
  Segment& last = segments_.back();
  if (segments_.size() > 1 && last.t0 > lastEvaluatedS_) {
    // Not started yet: replace its target; where it starts and from which radius stay.
    last.fHz = next.fHz;
    last.C1 = next.CMm;
    return last.index;
  }
  // The first boundary after the latest evaluated time, which lies in the last segment.
  const Point p = locate(std::max(lastEvaluatedS_, 0.0));
  Segment s;
  s.index = p.index + 1;
  s.t0 = p.startS + 1.0 / last.fHz;
  s.fHz = next.fHz;
  s.C0 = last.C1;
  s.C1 = next.CMm;
  segments_.push_back(s);
  // Rows and cycle figures come at most a few cycles behind the hand: older changes go, so a long
  // run keeps a handful.
  while (segments_.size() > 2 && segments_[1].index + kKeptCycles <= p.index) {
    segments_.erase(segments_.begin());
  }
  return s.index;
}

CircleCommand CircleSchedule::latest() const {
  std::lock_guard lock(mutex_);
  return {segments_.back().C1, segments_.back().fHz};
}

}  // namespace ballcloth::device
