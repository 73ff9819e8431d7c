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
  slipSteps_.clear();
  gyroPathMm_ = kinematicPathMm_ = 0.0;
  lastXce_.reset();
  lastXck_.reset();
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
      // A session recorded before the kinematic and fused estimates: ours, on its rows.
      const bool own = estimate_.started() && !followsRun_;
      if (row.XckMm) {
        p.XckMm = *row.XckMm;
      } else if (own) {
        p.XckMm = estimate_.kinematicContact();
      }
      if (row.XcfMm) {
        p.XcfMm = *row.XcfMm;
      } else if (own) {
        p.XcfMm = estimate_.fusedContact();
      }
    } else if (s.hasImu) {
      p.XceMm = estimate_.contactEstimate();
      p.XckMm = estimate_.kinematicContact();
      p.XcfMm = estimate_.fusedContact();
    }
    if (spinTargetDegPerS_) p.spinTargetDegPerS = *spinTargetDegPerS_;
    if (s.hasImu) addSlip(p);
    pushTail(s.tS, p.XcrMm, p.XcfMm.allFinite() ? p.XcfMm : p.XceMm, hasReference);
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

void LiveModel::addSlip(widgets::PlotSample& p) {
  if (lastXce_ && lastXck_ && p.XceMm.allFinite() && p.XckMm.allFinite()) {
    slipSteps_.push_back({p.tS, (p.XceMm - *lastXce_).norm(), (p.XckMm - *lastXck_).norm()});
    gyroPathMm_ += slipSteps_.back().gyroMm;
    kinematicPathMm_ += slipSteps_.back().kinematicMm;
  }
  lastXce_ = p.XceMm.allFinite() ? std::optional<Eigen::Vector2d>(p.XceMm) : std::nullopt;
  lastXck_ = p.XckMm.allFinite() ? std::optional<Eigen::Vector2d>(p.XckMm) : std::nullopt;
  while (!slipSteps_.empty() && slipSteps_.front().tS <= p.tS - spinWindowS_) {
    gyroPathMm_ -= slipSteps_.front().gyroMm;
    kinematicPathMm_ -= slipSteps_.front().kinematicMm;
    slipSteps_.pop_front();
  }
  if (slipSteps_.empty()) {
    // The running sums start again from nothing, so their rounding does not pile up.
    gyroPathMm_ = kinematicPathMm_ = 0.0;
    return;
  }
  const bool covered = p.tS - slipSteps_.front().tS >= 0.5 * spinWindowS_;
  if (covered) {
    if (const auto slip = device::slipIndicator(gyroPathMm_, kinematicPathMm_)) {
      p.slipIndicator = *slip;
    }
  }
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
