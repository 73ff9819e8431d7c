// Sweep rows for the tests of the sweep's table and figures.
#pragma once

#include "device/run/sweep_table.h"

namespace ballcloth::device {

// One run's row at 0.5 Hz with the radius and spin it measured.
SweepRow sweepRow(double target, int repeat, bool closed, double radius, double spin);

}  // namespace ballcloth::device
