#include "device/run/truth_figures.h"


namespace ballcloth::device {


TruthFigures::TruthFigures(double periodS) : spin_(periodS) {}

void TruthFigures::add(double tS, const CyclePosition& at, const Eigen::Vector2d& XcrMm,
                       const PlantTruth& truth) {
  const double error = (XcrMm - truth.XcMm).norm();
  ++samples_;
  errorSumMm_ += error;
  hasPose_ = hasPose_ && truth.hasPose;
  // Without a pose the cycles still count the error; the rotation stays at the identity.
  const Eigen::Quaterniond Q = truth.hasPose ? truth.Q : Eigen::Quaterniond::Identity();
  cycles_.add(tS, at, Q, error);
  spin_.add(tS, Q);
}

std::optional<SessionTruthSummary> TruthFigures::summary() const {
  if (samples_ == 0) return std::nullopt;
  SessionTruthSummary t;
  t.trackingErrorMm = errorSumMm_ / static_cast<double>(samples_);
  t.trackingErrorFinalMm = cycles_.finalTrackingErrorMm();
  t.hasPose = hasPose_;
  if (!hasPose_) return t;
  t.spinRateFinalDegPerS = cycles_.finalSpinDegPerS();
  const model::SpinAccumulator::NetSpin net = spin_.net();
  t.netRotationDeg = net.angleDeg;
  t.netAxis = net.axis;
  t.meanSpinDegPerS = net.meanDegPerS;
  return t;
}

}  // namespace ballcloth::device
