#include "device/run/sweep_measurement.h"

#include <cmath>
#include <stdexcept>

#include "device/run/run_controller.h"

namespace ballcloth::device {

SweepMeasurement measureSweepRun(const RecordedSession& session, const SweepJob& job) {
  SweepMeasurement m;
  const std::string where = session.dir.string() + ": ";
  if (!session.ok) {
    m.error = where + session.error;
    return m;
  }
  RunSummary summary;
  try {
    summary = summarizeSession(session);
  } catch (const std::invalid_argument& e) {
    m.error = where + e.what();
    return m;
  }
  if (summary.cycles < 1) {
    m.error = where + "the run holds no whole cycle";
    return m;
  }
  const double endS = summary.cycles / job.target.fHz + 1e-9;
  Eigen::Vector2d sum{0, 0};
  long n = 0;
  for (const SessionRow& row : session.samples.rows) {
    if (row.sample.tS < 0.0 || row.sample.tS > endS) continue;
    sum += row.XceMm;
    ++n;
  }
  if (n < 3) {
    m.error = where + "fewer than 3 rows in the whole cycles";
    return m;
  }
  const Eigen::Vector2d centre = sum / static_cast<double>(n);
  double radiusSum = 0.0;
  for (const SessionRow& row : session.samples.rows) {
    if (row.sample.tS < 0.0 || row.sample.tS > endS) continue;
    radiusSum += (row.XceMm - centre).norm();
  }
  SweepRow& r = m.row;
  r.targetDegPerS = job.target.targetDegPerS;
  r.repeat = job.repeat;
  r.closedLoop = job.closedLoop;
  r.fHz = job.target.fHz;
  r.radiusMm = radiusSum / static_cast<double>(n);
  r.radiusPlannedMm = job.target.radiusPlannedMm;
  r.spinDegPerS = summary.meanSpinDegPerS;
  r.spinPlannedDegPerS = job.target.spinPlannedDegPerS;
  r.session = session.dir.string();
  m.ok = true;
  return m;
}

}  // namespace ballcloth::device
