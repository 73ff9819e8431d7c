// ballcloth-cli's sweep figures: device/run/sweep_plot.cpp's functions, reached through the
// plotting part (plot_part.h) so that PLplot loads only when `sweep` draws. Only the program links
// this file, in place of sweep_plot.cpp (as fit_on_demand.cpp stands in for linear_map.cpp).
#include "app/cli/on_demand/plot_part.h"

namespace ballcloth::device {

std::string drawSweepFigure(const SweepPlotInput& input, SweepFigure figure, PlotFormat format,
                            const std::filesystem::path& file, int widthPx, int heightPx) {
  const auto plot = cli::part<cli::PlotPartTable>(cli::kPlotPartName);
  if (plot.table == nullptr) return plot.error;
  return plot.table->drawSweepFigure(input, figure, format, file, widthPx, heightPx);
}

std::vector<std::filesystem::path> drawSweepPlots(const SweepPlotInput& input,
                                                  const std::filesystem::path& dir,
                                                  std::string& error) {
  const auto plot = cli::part<cli::PlotPartTable>(cli::kPlotPartName);
  if (plot.table == nullptr) {
    error = plot.error;
    return {};
  }
  return plot.table->drawSweepPlots(input, dir, error);
}

}  // namespace ballcloth::device
