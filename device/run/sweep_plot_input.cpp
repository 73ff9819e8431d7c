#include "device/run/sweep_plot_input.h"

#include <algorithm>
#include <map>
#include <utility>

namespace ballcloth::device {
namespace {

double quantity(const SweepRow& r, SweepFigure figure) {
  return figure == SweepFigure::kRadius ? r.radiusMm : r.spinDegPerS;
}

}  // namespace

std::vector<SweepSeriesPoint> sweepSeries(const std::vector<SweepRow>& rows, bool closedLoop,
                                          SweepFigure figure) {
  std::map<double, SweepSeriesPoint> byTarget;
  for (const SweepRow& r : rows) {
    if (r.closedLoop != closedLoop) continue;
    const double v = quantity(r, figure);
    SweepSeriesPoint& p = byTarget[r.targetDegPerS];
    if (p.runs == 0) {
      p.targetDegPerS = r.targetDegPerS;
      p.min = p.max = v;
    }
    p.mean += v;
    p.min = std::min(p.min, v);
    p.max = std::max(p.max, v);
    ++p.runs;
  }
  std::vector<SweepSeriesPoint> out;
  for (auto& [target, p] : byTarget) {
    p.mean /= p.runs;
    out.push_back(p);
  }
  return out;
}

SweepPlotInput sweepPlotInput(std::vector<SweepRow> rows, double fHz, const model::LinearMap& map,
                              const model::Params& params, double zLimitMm) {
  SweepPlotInput input;
  const auto [lo, hi] = std::minmax_element(
      rows.begin(), rows.end(),
      [](const SweepRow& a, const SweepRow& b) { return a.targetDegPerS < b.targetDegPerS; });
  if (lo != rows.end()) {
    input.model = sweepModelCurve(lo->targetDegPerS, hi->targetDegPerS, fHz, map, params, zLimitMm);
  }
  input.rows = std::move(rows);
  return input;
}

}  // namespace ballcloth::device
