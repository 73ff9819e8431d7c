// The plotting part itself, ballcloth-cli-plot.so: device/run/sweep_plot.cpp with PLplot, behind
// the table that plot_on_demand.cpp calls.
#include "app/cli/on_demand/plot_part.h"

#include "ballcloth_version.h"

namespace {

const ballcloth::cli::PlotPartTable kTable = {
    {ballcloth::kVersion}, &ballcloth::device::drawSweepFigure, &ballcloth::device::drawSweepPlots};

}  // namespace

extern "C" const ballcloth::cli::PartHeader* ballcloth_cli_plot_part() { return &kTable.header; }
