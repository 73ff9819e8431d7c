// The two figures of a spin-rate sweep (the paper's Fig. 12), drawn with PLplot so that the CLI,
// which builds without Qt, and the GUI's Experiments tab show the same picture:
//
//   sweep_radius  the contact point's circle radius (mm) against the target rate, log axis;
//   sweep_spin    the spin rate reached (deg/s) against the target rate, log-log.
//
// Each shows the measured runs as the mean over the repeats of a target with a bar from the least
// to the greatest repeat, one series per loop (open, closed) that the table holds, against the
// model's curve (the planned radius C and the planned spin, sweep_plan.h). The legend sits to the
// right of the data. PNG through PLplot's pngcairo driver, SVG through its svg driver. What they
// show is prepared in sweep_plot_input.h; only the drawing here needs PLplot.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "device/run/sweep_plot_input.h"

namespace ballcloth::device {

enum class PlotFormat { kPng, kSvg };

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
