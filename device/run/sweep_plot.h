// The two figures of a spin-rate sweep (the paper's Fig. 12), drawn with PLplot so that the CLI,
// which builds without Qt, and the GUI's Experiments tab show the same picture:
//
//   sweep_radius  the contact point's circle radius (mm) against the target rate, log axis;
//   sweep_spin    the spin rate reached (deg/s) against the target rate, log-log.
//
// Each shows the measured runs as the mean over the repeats of a target with a bar from the least
// to the greatest repeat, one series per loop (open, closed) that the table holds, against the
// model's curve (the planned radius C and the planned spin, sweep_plan.h). The legend sits to the
// right of the data. PNG through PLplot's pngcairo driver, SVG through its svg driver.
#pragma once

#include <filesystem>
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
enum class PlotFormat { kPng, kSvg };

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

// Draws one figure into `file` (widthPx x heightPx). Returns an error message, empty on success.
// Serialised internally: PLplot keeps global state.
std::string drawSweepFigure(const SweepPlotInput& input, SweepFigure figure, PlotFormat format,
                            const std::filesystem::path& file, int widthPx = 1000,
                            int heightPx = 620);

// Draws both figures as PNG and SVG into dir: sweep_radius.{png,svg}, sweep_spin.{png,svg}.
// Returns the files written, or fills `error`.
std::vector<std::filesystem::path> drawSweepPlots(const SweepPlotInput& input,
                                                  const std::filesystem::path& dir,
                                                  std::string& error);

}  // namespace ballcloth::device
