// What the two figures of a spin-rate sweep show (device/run/sweep_plot.h draws them): the rows of
// the table grouped into series, the model's curve, the caption and the words. Plain data and
// arithmetic, apart from the drawing, so that a program that only prepares the figures does not
// need PLplot.
#pragma once

#include <string>
#include <vector>

#include "device/run/sweep_plan.h"
#include "device/run/sweep_table.h"

namespace ballcloth::device {

// The words of the figures, English by default (the CLI); the GUI passes its translations.
struct SweepPlotText {
  std::string radiusTitle = "Spin-rate sweep: contact circle radius";
  std::string spinTitle = "Spin-rate sweep: spin rate reached";
  std::string xLabel = "target spin rate (deg/s)";
  std::string radiusLabel = "radius of the dead-reckoned contact point (mm)";
  std::string spinLabel = "spin rate reached |ω#dG#u| (deg/s)";  // #d..#u: PLplot subscript
  std::string model = "model (planned)";
  std::string openLoop = "open loop: mean, min-max";
  std::string closedLoop = "closed loop: mean, min-max";
};

struct SweepPlotInput {
  std::vector<SweepRow> rows;
  std::vector<SweepTargetPlan> model;  // by target (sweepModelCurve); drawn as a line
  // Says where the runs came from, under the title, e.g. "simulated bench, ideal".
  std::string caption;
  SweepPlotText text;
};

enum class SweepFigure { kRadius, kSpin };

// The mean and the range of one series at one target.
struct SweepSeriesPoint {
  double targetDegPerS = 0.0;
  double mean = 0.0;
  double min = 0.0;
  double max = 0.0;
  int runs = 0;
};
// The rows of one loop, grouped by target (ascending), for the figure's quantity.
std::vector<SweepSeriesPoint> sweepSeries(const std::vector<SweepRow>& rows, bool closedLoop,
                                          SweepFigure figure);

// The figures' input for a table: its rows and the model's curve (sweepModelCurve) from the least
// to the greatest target of the table at the sweep's f (none for an empty table).
SweepPlotInput sweepPlotInput(std::vector<SweepRow> rows, double fHz, const model::LinearMap& map,
                              const model::Params& params, double zLimitMm);

}  // namespace ballcloth::device
