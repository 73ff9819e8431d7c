// The plotting part of ballcloth-cli (on_demand_part.h): the sweep's figures drawn with PLplot
// (device/run/sweep_plot.h), which loads PLplot, its drivers' libraries and FreeType. Only `sweep`
// loads it, when it draws; its child runs never do.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/cli/on_demand/on_demand_part.h"
#include "device/run/sweep_plot.h"

namespace ballcloth::cli {

inline constexpr const char* kPlotPartName = "plot";

struct PlotPartTable {
  PartHeader header;
  std::string (*drawSweepFigure)(const device::SweepPlotInput& input, device::SweepFigure figure,
                                 device::PlotFormat format, const std::filesystem::path& file,
                                 int widthPx, int heightPx);
  std::vector<std::filesystem::path> (*drawSweepPlots)(const device::SweepPlotInput& input,
                                                       const std::filesystem::path& dir,
                                                       std::string& error);
};

}  // namespace ballcloth::cli
