#include "app/gui/live_model.h"

#include <cmath>
#include <numbers>

#include "model/orientation.h"

namespace ballcloth::gui {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

void trim(std::deque<std::pair<double, Eigen::Vector2d>>& times, double fromS,
          std::vector<Eigen::Vector2d>& out) {
  while (!times.empty() && times.front().first < fromS) times.pop_front();
  out.clear();
  out.reserve(times.size());
  for (const auto& [t, p] : times) out.push_back(p);
}

}  // namespace

LiveModel::LiveModel(const model::Params& p) : params_(p), solver_(p), estimate_(p) { reset(); }

void LiveModel::setParams(const model::Params& p) {
  params_ = p;
  solver_ = model::EquilibriumSolver(p);
  estimate_ = device::BallEstimator(p);
  lastOk_.reset();
  reset();
}

void LiveModel::reset() {
  estimate_.reset();
  estimateHasReference_ = false;
  followsRun_ = false;
  orientation_ = Eigen::Quaterniond::Identity();
  twistDeg_ = 0.0;
  twistTimes_.clear();
  hasSample_ = false;
  equilibriumStale_ = true;
  refTimes_.clear();
  measTimes_.clear();
  referenceTail_.clear();
  measuredTail_.clear();
}

std::vector<widgets::PlotSample> LiveModel::add(std::span<const device::SessionRow> rows,
                                                bool hasReference) {
  std::vector<widgets::PlotSample> out;
  out.reserve(rows.size());
  for (const device::SessionRow& row : rows) {
    const device::Sample& s = row.sample;
    if (hasSample_ && s.tS < last_.tS) reset();  // time went back: a new stream
    if (row.orientation) {
      // A live run: its estimator's Q and Xce are shown; ours stays idle, so that after the run it
      // starts afresh rather than from wherever it was before.
      if (!followsRun_) {
        estimate_.reset();
        estimateHasReference_ = false;
        twistDeg_ = 0.0;
        twistTimes_.clear();
      }
      followsRun_ = true;
      orientation_ = *row.orientation;
    } else {
      if (followsRun_) {
        twistDeg_ = 0.0;
        twistTimes_.clear();
      }
      followsRun_ = false;
      // A replay's rows carry the recording's estimate: ours starts again on its first row so that
      // it is the recording's own, whatever came before.
      if (hasReference && !estimateHasReference_ && estimate_.started()) {
        estimate_.reset();
        twistDeg_ = 0.0;
        twistTimes_.clear();
      }
      if (s.hasImu && !estimate_.started()) {
        estimate_.add(s, startContact(row, hasReference));
        estimateHasReference_ = hasReference;
      } else {
        estimate_.add(s, Eigen::Vector2d::Zero());  // the start point is used on the first only
      }
      orientation_ = estimate_.orientation();
    }
    widgets::PlotSample p;
    p.tS = s.tS;
    if (s.hasImu) {
      addSpin(p);
      p.eulerDeg = model::rollPitchYawFromQuaternion(orientation_) * kDegPerRad;
    }
    if (hasReference) {
      p.XcrMm = row.XcrMm;
      p.XceMm = row.XceMm;
      if (row.commandMm) p.XccMm = *row.commandMm;
    } else if (s.hasImu) {
      p.XceMm = estimate_.contactEstimate();
    }
    if (spinTargetDegPerS_) p.spinTargetDegPerS = *spinTargetDegPerS_;
    pushTail(s.tS, p.XcrMm, p.XceMm, hasReference);
    out.push_back(p);
    last_ = s;
    hasSample_ = true;
    equilibriumStale_ = true;
  }
  if (hasSample_) {
    trim(refTimes_, last_.tS - tailS_, referenceTail_);
    trim(measTimes_, last_.tS - tailS_, measuredTail_);
  }
  return out;
}

void LiveModel::addSpin(widgets::PlotSample& p) {
  const Eigen::Quaterniond& q = orientation_;
  const double twist = 2.0 * std::atan2(q.z(), q.w()) * kDegPerRad;
  const double previous = twistTimes_.empty() ? 0.0 : std::remainder(twistDeg_, 360.0);
  twistDeg_ += std::remainder(twist - previous, 360.0);
  twistTimes_.emplace_back(p.tS, twistDeg_);
  while (twistTimes_.size() > 2 && twistTimes_[1].first <= p.tS - spinWindowS_) {
    twistTimes_.pop_front();
  }
  const double span = p.tS - twistTimes_.front().first;
  if (span >= 0.5 * spinWindowS_) p.spinDegPerS = (twistDeg_ - twistTimes_.front().second) / span;
}

Eigen::Vector2d LiveModel::startContact(const device::SessionRow& row, bool hasReference) {
  if (hasReference) return row.XceMm;
  const model::Equilibrium eq =
      lastOk_ ? solver_.solve(row.sample.zMm, *lastOk_) : solver_.solve(row.sample.zMm);
  if (!eq.ok()) return Eigen::Vector2d::Zero();  // no taut cloth there: the cloth's centre
  lastOk_ = eq;
  return eq.Xc;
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
