#include "device/run/run_evaluator.h"

#include <cmath>

#include "device/run/run_summary_record.h"

namespace ballcloth::device {


nlohmann::json toJson(const RunSummary& s) { return toJson(toSessionSummary(s)); }

RunEvaluator::RunEvaluator(double R, double periodS)
    : estimate_(R), spin_(periodS), periodS_(periodS) {}

BenchRow RunEvaluator::add(const Sample& s, const Eigen::Vector2d& XcrMm,
                           const Eigen::Vector2d& Xce0Mm) {
  return add(s, XcrMm, Xce0Mm, fixedCyclePosition(s.tS, periodS_));
}

BenchRow RunEvaluator::add(const Sample& s, const Eigen::Vector2d& XcrMm,
                           const Eigen::Vector2d& Xce0Mm, const CyclePosition& cycle) {
  estimate_.add(s, Xce0Mm);
  BenchRow row{s, XcrMm, estimate_.contactEstimate(), estimate_.orientation(), std::nullopt};
  spin_.add(s.tS, estimate_.orientation());
  ++samples_;
  const double error = (row.XcrMm - row.XceMm).norm();
  errorSumMm_ += error;
  cycles_.add(s.tS, cycle, estimate_.orientation(), error);
  return row;
}

RunSummary RunEvaluator::summary() const {
  RunSummary r;
  r.samples = samples_;
  if (r.samples == 0) return r;
  const double span = spin_.lastTS() - spin_.firstTS();
  // Rounded to the nanosecond, like the sample times.
  r.durationS = std::round(span * 1e9) * 1e-9;
  r.trackingErrorMm = errorSumMm_ / static_cast<double>(r.samples);
  r.spinRateFinalDegPerS = cycles_.finalSpinDegPerS();
  r.trackingErrorFinalMm = cycles_.finalTrackingErrorMm();
  r.cycles = spin_.wholeCycles();
  const model::SpinAccumulator::NetSpin net = spin_.net();
  r.netRotationDeg = net.angleDeg;
  r.netAxis = net.axis;
  r.meanSpinDegPerS = net.meanDegPerS;
  return r;
}

}  // namespace ballcloth::device
