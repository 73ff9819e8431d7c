#include "app/gui/live_model.h"

#include <cmath>
#include <numbers>

namespace ballcloth::gui {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
// Longest gap between samples that is integrated as one step; a longer one (a pause in the stream)
// is a restart of the integration, not 10 s of the last rate.
constexpr double kMaxStepS = 0.5;

void trim(std::deque<std::pair<double, Eigen::Vector2d>>& times, double fromS,
          std::vector<Eigen::Vector2d>& out) {
  while (!times.empty() && times.front().first < fromS) times.pop_front();
  out.clear();
  out.reserve(times.size());
  for (const auto& [t, p] : times) out.push_back(p);
}

}  // namespace

LiveModel::LiveModel(const model::Params& p) : params_(p), solver_(p) { reset(); }

void LiveModel::setParams(const model::Params& p) {
  params_ = p;
  solver_ = model::EquilibriumSolver(p);
  lastOk_.reset();
  reset();
}

void LiveModel::reset() {
  reckoner_.emplace(params_.R);
  twistDeg_ = 0.0;
  twistTimes_.clear();
  hasSample_ = false;
  equilibriumStale_ = true;
  refTimes_.clear();
  measTimes_.clear();
  referenceTail_.clear();
  measuredTail_.clear();
}

Eigen::Quaterniond LiveModel::orientation() const { return reckoner_->orientation(); }

std::vector<widgets::PlotSample> LiveModel::add(std::span<const device::SessionRow> rows,
                                                bool hasReference) {
  std::vector<widgets::PlotSample> out;
  out.reserve(rows.size());
  for (const device::SessionRow& row : rows) {
    const device::Sample& s = row.sample;
    if (hasSample_ && s.tS < lastTS_) reset();  // time went back: a new stream
    widgets::PlotSample p;
    p.tS = s.tS;
    if (s.hasImu) {
      const double dt = hasSample_ ? s.tS - lastTS_ : 0.0;
      if (dt > 0.0 && dt <= kMaxStepS) reckoner_->update(s.gyroDps * kRadPerDeg, s.accG, dt);
      const Eigen::Quaterniond& q = reckoner_->orientation();
      const double twist = 2.0 * std::atan2(q.z(), q.w()) / kRadPerDeg;
      const double previous = twistTimes_.empty() ? 0.0 : std::remainder(twistDeg_, 360.0);
      twistDeg_ += std::remainder(twist - previous, 360.0);
      twistTimes_.emplace_back(s.tS, twistDeg_);
      while (twistTimes_.size() > 2 && twistTimes_[1].first <= s.tS - spinWindowS_) twistTimes_.pop_front();
      const double span = s.tS - twistTimes_.front().first;
      if (span >= 0.5 * spinWindowS_) p.spinDegPerS = (twistDeg_ - twistTimes_.front().second) / span;
      // Roll, pitch, yaw of the ball (ZYX convention), wrapped to +-180 deg.
      const Eigen::Vector3d ypr = reckoner_->orientation().toRotationMatrix().eulerAngles(2, 1, 0);
      p.eulerDeg = Eigen::Vector3d(ypr[2], ypr[1], ypr[0]) / kRadPerDeg;
      for (int i = 0; i < 3; ++i) p.eulerDeg[i] = std::remainder(p.eulerDeg[i], 360.0);
    }
    if (hasReference) {
      p.XcrMm = row.XcrMm;
      p.XceMm = row.XceMm;
    } else if (s.hasImu) {
      p.XceMm = reckoner_->contactEstimate();
    }
    if (spinTargetDegPerS_) p.spinTargetDegPerS = *spinTargetDegPerS_;
    pushTail(s.tS, p.XcrMm, p.XceMm, hasReference);
    out.push_back(p);
    last_ = s;
    lastTS_ = s.tS;
    hasSample_ = true;
    equilibriumStale_ = true;
  }
  if (hasSample_) {
    trim(refTimes_, lastTS_ - tailS_, referenceTail_);
    trim(measTimes_, lastTS_ - tailS_, measuredTail_);
  }
  return out;
}

void LiveModel::pushTail(double tS, const Eigen::Vector2d& Xcr, const Eigen::Vector2d& Xce,
                         bool hasReference) {
  if (hasReference) refTimes_.emplace_back(tS, Xcr);
  if (Xce.allFinite()) measTimes_.emplace_back(tS, Xce);
}

const model::Equilibrium& LiveModel::equilibrium() {
  if (!equilibriumStale_) return eq_;
  const Eigen::Vector2d u = hasSample_ ? last_.zMm : Eigen::Vector2d::Zero();
  eq_ = lastOk_ ? solver_.solve(u, *lastOk_) : solver_.solve(u);
  if (eq_.ok()) lastOk_ = eq_;
  equilibriumStale_ = false;
  return eq_;
}

}  // namespace ballcloth::gui
