// The spin of a run over its whole cycles (docs/model.md section 7), accumulated one orientation
// sample at a time in constant memory: the streaming form of evaluateSpin (model/evaluation.h).
//
// A run of any length keeps only the first and the latest sample, the orientation at the last
// cycle boundary it has passed and the running sums over the cycles before it. Cycle boundary k is
// at t0 + k / f (t0: the first sample); its orientation is the slerp between the two samples that
// bracket it, taken when the later of them arrives, exactly as OrientationSeries::at would take it
// from the whole series. So evaluate() over the N whole cycles the samples cover gives, to the bit,
// what evaluateSpin(series, f, N, t0) gives on the series of every sample added.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "model/evaluation.h"
#include "model/orientation.h"

namespace ballcloth::model {

class SpinAccumulator {
 public:
  // periodS: the reference's period 1/f, > 0 and finite; else std::invalid_argument.
  explicit SpinAccumulator(double periodS);

  // One orientation sample (body -> base). Returns false and changes nothing for a non-finite time
  // or orientation, or a time before the latest sample's.
  bool add(double tS, const Eigen::Quaterniond& Q);

  long samples() const { return samples_; }
  double firstTS() const { return firstTS_; }
  double lastTS() const { return lastTS_; }
  // The orientations of the first and the latest sample as added (identity before any).
  const Eigen::Quaterniond& firstQ() const { return firstQ_; }
  const Eigen::Quaterniond& lastQ() const { return lastQ_; }

  // Whole cycles from the first to the latest sample, allowing 1 ns for the rounding of sample
  // times (as evaluateSpin does); 0 before two samples.
  int wholeCycles() const;
  // The spin over wholeCycles() cycles from the first sample (the fields of SpinEvaluation).
  // Throws std::logic_error when wholeCycles() is 0.
  SpinEvaluation evaluate() const;

  // The run's net rotation as the summaries report it, in degrees: over the whole cycles
  // (evaluate()) when there is one, else the rotation from the first to the latest sample, signed
  // positive counter-clockwise about the vertical, and the mean rate over that span (zero before
  // two samples).
  struct NetSpin {
    double angleDeg = 0.0;
    Eigen::Vector3d axis{0.0, 0.0, 1.0};
    double meanDegPerS = 0.0;
  };
  NetSpin net() const;

 private:
  // The time of cycle boundary k, computed as evaluateSpin computes it.
  double boundaryTS(int k) const { return firstTS_ + k / fHz_; }

  double periodS_;
  double fHz_;
  long samples_ = 0;
  double firstTS_ = 0.0;
  double lastTS_ = 0.0;
  Eigen::Quaterniond firstQ_ = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond lastQ_ = Eigen::Quaterniond::Identity();
  // Boundaries 0 .. passed_ - 1 are behind us (boundary 0 at the first sample, the others before
  // the latest sample); the cycles between them are summed in done_ and axisSum_.
  int passed_ = 0;
  Eigen::Quaterniond boundaryQ_ = Eigen::Quaterniond::Identity();  // at boundary passed_ - 1
  SpinEvaluation done_;
  Eigen::Vector3d axisSum_ = Eigen::Vector3d::Zero();
};

}  // namespace ballcloth::model
