// The spin-rate loop's commanded circles over plan time (docs/model.md section 12.2), shared
// between the hand's thread, which evaluates the input, and the run control's thread, which
// changes it. Thread-safe.
//
// Cycle n runs from t_n to t_n + 1/f_n with the contact point at
//     Xc(t) = C(t) (cos th, -sin th),  th = 2 pi f_n (t - t_n),
// the clockwise circle of section 6.1, and the input u = (1/k) B^-1 Xc (section 6.3). A change
// (C, f) takes effect at a cycle boundary the hand has not evaluated yet: over that cycle C moves
// from the old radius to the new one along a smoothstep in the cycle's phase, at the new f. At
// every boundary th = 0 and C is the same on both sides, so the input never steps; after the last
// change the circle keeps its radius and frequency.
#pragma once

#include <Eigen/Core>
#include <mutex>
#include <vector>

#include "device/run/cycle_figures.h"
#include "device/run/spin_rate_law.h"
#include "model/linear_map.h"

namespace ballcloth::device {

class CircleSchedule {
 public:
  CircleSchedule(const model::LinearMap& map, double R, const CircleCommand& initial);

  // The hand's side: u(t), mm; remembers t as evaluated.
  Eigen::Vector2d inputAt(double tS);
  // The reference Xcr(t), mm (the commanded circle).
  Eigen::Vector2d referenceAt(double tS) const;
  CyclePosition positionAt(double tS) const;
  // The model's mean w over cycle `index` (its ramp included).
  double meanTurnsOfCycle(long index) const;
  // Whether the radius changes over cycle `index` (the ramp of a change).
  bool isRampCycle(long index) const;

  // Change to `next` from the first cycle the hand has not started; a change not yet started is
  // replaced. Returns the index of the cycle where it starts.
  long request(const CircleCommand& next);
  // What runs at the latest evaluated time, and what the last change asks for.
  CircleCommand latest() const;

 private:
  struct Segment {
    long index = 0;    // the cycle it starts
    double t0 = 0.0;   // its start
    double fHz = 0.5;  // from t0 on
    double C0 = 0.0;   // radius at t0, ramping over the cycle to C1
    double C1 = 0.0;
  };
  struct Point {
    long index = 0;
    double startS = 0.0;
    double phase = 0.0;  // cycle fraction in [0, 1)
    double CMm = 0.0;
  };
  Point locate(double tS) const;  // under the lock
  Eigen::Vector2d contact(const Point& p) const;

  mutable std::mutex mutex_;
  Eigen::Matrix2d inverse_;  // (1/k) B^-1
  double R_;
  std::vector<Segment> segments_;  // by start; few (one per change)
  double lastEvaluatedS_ = -1.0;
};

}  // namespace ballcloth::device
