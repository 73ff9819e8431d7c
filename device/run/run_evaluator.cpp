#include "device/run/run_evaluator.h"

#include <cmath>
#include <numbers>

#include "device/run/run_summary_record.h"

namespace ballcloth::device {

namespace {
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
}  // namespace

nlohmann::json toJson(const RunSummary& s) { return toJson(toSessionSummary(s)); }

RunEvaluator::RunEvaluator(const model::Params& p, double periodS, ContactEstimate trackBy)
    : estimate_(p), spin_(periodS), periodS_(periodS), trackBy_(trackBy) {}

SessionRow RunEvaluator::add(const Sample& s, const Eigen::Vector2d& XcrMm,
                             const Eigen::Vector2d& Xce0Mm) {
  return add(s, XcrMm, Xce0Mm, fixedCyclePosition(s.tS, periodS_));
}

SessionRow RunEvaluator::add(const Sample& s, const Eigen::Vector2d& XcrMm,
                             const Eigen::Vector2d& Xce0Mm, const CyclePosition& cycle) {
  estimate_.add(s, Xce0Mm);
  SessionRow row{s,
                 XcrMm,
                 estimate_.contactEstimate(),
                 estimate_.orientation(),
                 std::nullopt,
                 estimate_.kinematicContact(),
                 estimate_.fusedContact()};
  spin_.add(s.tS, estimate_.orientation());
  ++samples_;
  const double error = (row.XcrMm - estimate_.contact(trackBy_)).norm();
  errorSumMm_ += error;
  cycles_.add(s.tS, cycle, estimate_.orientation(), error, estimate_.lastSteps());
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
  r.trackedBy = trackBy_;
  r.slipIndicator = cycles_.finalSlip();
  if (const int cycles = spin_.wholeCycles(); cycles >= 1) {
    const model::SpinEvaluation e = spin_.evaluate();
    r.cycles = cycles;
    r.netRotationDeg = e.accumulatedAngleRad * kDegPerRad;
    r.netAxis = e.accumulatedAxis;
    r.meanSpinDegPerS = e.meanSpinRateRadPerS * kDegPerRad;
  } else if (span > 0.0) {
    const model::AxisAngle net = model::netRotation(spin_.firstQ(), spin_.lastQ());
    const double sign = net.axis.z() >= 0.0 ? 1.0 : -1.0;
    r.netRotationDeg = sign * net.angleRad * kDegPerRad;
    r.netAxis = sign * net.axis;
    r.meanSpinDegPerS = r.netRotationDeg / span;
  }
  return r;
}

}  // namespace ballcloth::device
