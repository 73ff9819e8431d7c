#include "model/spin_accumulator.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace ballcloth::model {

namespace {
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
}  // namespace

SpinAccumulator::SpinAccumulator(double periodS) : periodS_(periodS), fHz_(1.0 / periodS) {
  if (!std::isfinite(periodS) || periodS <= 0.0) {
    throw std::invalid_argument("spin accumulator: the period must be > 0 s, got " +
                                std::to_string(periodS));
  }
}

bool SpinAccumulator::add(double tS, const Eigen::Quaterniond& Q) {
  if (!std::isfinite(tS) || !Q.coeffs().allFinite() || (samples_ > 0 && tS < lastTS_)) {
    return false;
  }
  const Eigen::Quaterniond Qn = Q.normalized();
  if (samples_ == 0) {
    firstTS_ = tS;
    firstQ_ = Q;
    boundaryQ_ = Qn;  // boundary 0 is the first sample itself
    passed_ = 1;
  } else {
    // Every boundary from the latest sample up to (not including) this one lies between the two:
    // this sample is the first after it, the latest one the last at or before it.
    const Eigen::Quaterniond previous = lastQ_.normalized();
    for (double tb = boundaryTS(passed_); tb < tS; tb = boundaryTS(passed_)) {
      const Eigen::Quaterniond Qb = previous.slerp((tb - lastTS_) / (tS - lastTS_), Qn);
      addSpinCycle(done_, axisSum_, boundaryQ_, Qb);
      boundaryQ_ = Qb;
      ++passed_;
    }
  }
  lastTS_ = tS;
  lastQ_ = Q;
  ++samples_;
  return true;
}

int SpinAccumulator::wholeCycles() const {
  if (samples_ < 2) return 0;
  const int covered =
      static_cast<int>(std::floor((lastTS_ - firstTS_ + kSampleTimeSlackS) / periodS_));
  // The boundaries already passed lie before the latest sample, so they are covered whatever the
  // rounding of the line above.
  return std::max(covered, passed_ - 1);
}

SpinEvaluation SpinAccumulator::evaluate() const {
  const int cycles = wholeCycles();
  if (cycles < 1) {
    throw std::logic_error("spin accumulator: no whole cycle yet (" + std::to_string(samples_) +
                           " samples over " + std::to_string(lastTS_ - firstTS_) + " s)");
  }
  SpinEvaluation e = done_;
  Eigen::Vector3d axisSum = axisSum_;
  // Boundaries at or (within the slack) after the latest sample: the series ends there, so the
  // orientation there is the latest one.
  Eigen::Quaterniond end = boundaryQ_;
  for (int k = passed_; k <= cycles; ++k) {
    const Eigen::Quaterniond next = lastQ_.normalized();
    addSpinCycle(e, axisSum, end, next);
    end = next;
  }
  const AxisAngle net = netRotation(firstQ_.normalized(), end);
  e.netAxis = net.axis;
  e.netAngleRad = net.angleRad;
  finishSpin(e, axisSum, fHz_, cycles);
  return e;
}

SpinAccumulator::NetSpin SpinAccumulator::net() const {
  NetSpin n;
  if (wholeCycles() >= 1) {
    const SpinEvaluation e = evaluate();
    n.angleDeg = e.accumulatedAngleRad * kDegPerRad;
    n.axis = e.accumulatedAxis;
    n.meanDegPerS = e.meanSpinRateRadPerS * kDegPerRad;
  } else if (const double span = lastTS_ - firstTS_; span > 0.0) {
    const AxisAngle rotation = netRotation(firstQ_, lastQ_);
    const double sign = rotation.axis.z() >= 0.0 ? 1.0 : -1.0;
    n.angleDeg = sign * rotation.angleRad * kDegPerRad;
    n.axis = sign * rotation.axis;
    n.meanDegPerS = n.angleDeg / span;
  }
  return n;
}

}  // namespace ballcloth::model
