#include "tests/device/run/sweep_rows_support.h"

namespace ballcloth::device {

SweepRow sweepRow(double target, int repeat, bool closed, double radius, double spin) {
  SweepRow r;
  r.targetDegPerS = target;
  r.repeat = repeat;
  r.closedLoop = closed;
  r.fHz = 0.5;
  r.radiusMm = radius;
  r.spinDegPerS = spin;
  return r;
}

}  // namespace ballcloth::device
