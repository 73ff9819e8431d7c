#include "device/run/sweep_measurement.h"

#include <cmath>
#include <stdexcept>

#include "device/run/run_controller.h"

namespace ballcloth::device {

namespace {

// The mean distance of the points `at` gives for the rows `take` accepts from their mean; none
// with fewer than 3 points.
template <typename Take, typename At>
std::optional<double> meanRadiusMm(const std::vector<SessionRow>& rows, Take take, At at) {
  Eigen::Vector2d sum{0, 0};
  long n = 0;
  for (const SessionRow& row : rows) {
    if (!take(row)) continue;
    if (const std::optional<Eigen::Vector2d> p = at(row)) {
      sum += *p;
      ++n;
    }
  }
  if (n < 3) return std::nullopt;
  const Eigen::Vector2d centre = sum / static_cast<double>(n);
  double radiusSum = 0.0;
  for (const SessionRow& row : rows) {
    if (!take(row)) continue;
    if (const std::optional<Eigen::Vector2d> p = at(row)) radiusSum += (*p - centre).norm();
  }
  return radiusSum / static_cast<double>(n);
}

}  // namespace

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
  const auto& rows = session.samples.rows;
  const auto inCycles = [endS](const SessionRow& row) {
    return row.sample.tS >= 0.0 && row.sample.tS <= endS;
  };
  const std::optional<double> radius =
      meanRadiusMm(rows, inCycles, [](const SessionRow& row) { return std::optional(row.XceMm); });
  if (!radius) {
    m.error = where + "fewer than 3 rows in the whole cycles";
    return m;
  }
  SweepRow& r = m.row;
  r.targetDegPerS = job.target.targetDegPerS;
  r.repeat = job.repeat;
  r.closedLoop = job.closedLoop;
  r.fHz = job.target.fHz;
  r.radiusMm = *radius;
  r.radiusPlannedMm = job.target.radiusPlannedMm;
  r.spinDegPerS = summary.meanSpinDegPerS;
  r.spinPlannedDegPerS = job.target.spinPlannedDegPerS;
  if (session.samples.hasTruth) {
    r.radiusTrueMm = meanRadiusMm(rows, inCycles, [](const SessionRow& row) {
      return row.truth ? std::optional(row.truth->XcMm) : std::nullopt;
    });
    if (summary.truth && summary.truth->hasPose) {
      r.spinTrueDegPerS = std::abs(summary.truth->meanSpinDegPerS);
    }
  }
  r.session = session.dir.string();
  m.ok = true;
  return m;
}

}  // namespace ballcloth::device
