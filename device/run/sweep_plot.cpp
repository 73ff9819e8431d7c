#include "device/run/sweep_plot.h"

#include <plplot.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

namespace ballcloth::device {
namespace {

// PLplot's colour map 0 as this file uses it.
enum Colour : PLINT {
  kBackground = 0,
  kForeground = 1,
  kModel = 2,
  kOpen = 3,
  kClosed = 4,
  kGrid = 5
};

// A closed-loop point sits this factor right of its target so that its bar does not hide the open
// loop's (the axis is logarithmic, so the shift looks the same at every target).
constexpr double kClosedShift = 1.04;

std::mutex& plplotMutex() {
  static std::mutex m;
  return m;
}

double modelQuantity(const SweepTargetPlan& p, SweepFigure figure) {
  return figure == SweepFigure::kRadius ? p.radiusPlannedMm : p.spinPlannedDegPerS;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return lo > hi; }
};

}  // namespace

std::string drawSweepFigure(const SweepPlotInput& input, SweepFigure figure, PlotFormat format,
                            const std::filesystem::path& file, int widthPx, int heightPx) {
  const bool logY = figure == SweepFigure::kSpin;
  const std::vector<SweepSeriesPoint> series[2] = {sweepSeries(input.rows, false, figure),
                                                   sweepSeries(input.rows, true, figure)};
  Range xs;
  Range ys;
  const auto addY = [&](double v) {
    if (!logY || v > 0.0) ys.add(v);
  };
  for (const auto& s : series) {
    for (const SweepSeriesPoint& p : s) {
      xs.add(p.targetDegPerS);
      addY(p.min);
      addY(p.max);
    }
  }
  for (const SweepTargetPlan& p : input.model) {
    xs.add(p.targetDegPerS);
    addY(modelQuantity(p, figure));
  }
  if (xs.empty() || ys.empty() || xs.lo <= 0.0) return "nothing to plot: no runs and no model curve";

  const double x0 = std::log10(xs.lo) - 0.15;
  const double x1 = std::log10(xs.hi) + 0.15;
  double y0 = 0.0;
  double y1 = ys.hi * 1.12;
  if (logY) {
    y0 = std::floor(std::log10(ys.lo) - 0.1);
    y1 = std::ceil(std::log10(ys.hi) + 0.1);
  }
  if (!(y1 > y0)) y1 = y0 + 1.0;
  const auto toY = [&](double v) { return logY ? std::log10(std::max(v, 1e-300)) : v; };

  std::lock_guard lock(plplotMutex());
  plsdev(format == PlotFormat::kPng ? "pngcairo" : "svg");
  plsfnam(file.c_str());
  plspage(0.0, 0.0, widthPx, heightPx, 0, 0);
  plscmap0n(8);
  plscol0(kBackground, 255, 255, 255);
  plscol0(kForeground, 0, 0, 0);
  plscol0(kModel, 110, 110, 110);
  plscol0(kOpen, 31, 95, 180);
  plscol0(kClosed, 214, 85, 20);
  plscol0(kGrid, 215, 215, 215);
  plinit();
  pladv(0);
  plschr(0.0, 1.0);
  plvpor(0.09, 0.60, 0.18, 0.88);
  plwind(x0, x1, y0, y1);
  plwidth(1.0);
  plcol0(kGrid);  // the grid light, under the data; the axes black on top of it
  plbox("gl", 0.0, 0, logY ? "gl" : "g", 0.0, 0);
  plcol0(kForeground);
  plbox("bclnst", 0.0, 0, logY ? "bclnstv" : "bcnstv", 0.0, 0);

  const SweepPlotText& words = input.text;
  const std::string& title = figure == SweepFigure::kRadius ? words.radiusTitle : words.spinTitle;
  const std::string& yLabel = figure == SweepFigure::kRadius ? words.radiusLabel : words.spinLabel;
  pllab(words.xLabel.c_str(), yLabel.c_str(), "");
  plschr(0.0, 1.25);
  plmtex("t", 1.5, 0.5, 0.5, title.c_str());
  plschr(0.0, 0.85);
  // Under the axis label, left-aligned: where the runs came from (a model or the bench).
  if (!input.caption.empty()) plmtex("b", 5.6, 0.0, 0.0, input.caption.c_str());

  std::vector<const char*> texts;
  std::vector<PLINT> opts, lineColours, lineStyles, symbolColours, symbolNumbers;
  std::vector<PLFLT> lineWidths, symbolScales;
  std::vector<const char*> symbols;
  const auto legendEntry = [&](const char* text, PLINT opt, PLINT colour, const char* symbol) {
    texts.push_back(text);
    opts.push_back(opt);
    lineColours.push_back(colour);
    lineStyles.push_back(1);
    lineWidths.push_back(2.0);
    symbolColours.push_back(colour);
    symbolScales.push_back(1.0);
    symbolNumbers.push_back(1);
    symbols.push_back(symbol);
  };

  if (!input.model.empty()) {
    std::vector<PLFLT> mx, my;
    for (const SweepTargetPlan& p : input.model) {
      const double v = modelQuantity(p, figure);
      if (logY && v <= 0.0) continue;
      mx.push_back(std::log10(p.targetDegPerS));
      my.push_back(toY(v));
    }
    plcol0(kModel);
    plwidth(2.0);
    plline(static_cast<PLINT>(mx.size()), mx.data(), my.data());
    legendEntry(words.model.c_str(), PL_LEGEND_LINE, kModel, "");
  }
  const char* seriesNames[2] = {words.openLoop.c_str(), words.closedLoop.c_str()};
  const char* seriesSymbols[2] = {"#(840)", "#(841)"};
  const PLINT seriesColours[2] = {kOpen, kClosed};
  for (int loop = 0; loop < 2; ++loop) {
    if (series[loop].empty()) continue;
    std::vector<PLFLT> px, py, lo, hi;
    for (const SweepSeriesPoint& p : series[loop]) {
      px.push_back(std::log10(p.targetDegPerS * (loop == 1 ? kClosedShift : 1.0)));
      py.push_back(toY(p.mean));
      lo.push_back(toY(p.min));
      hi.push_back(toY(p.max));
    }
    const auto n = static_cast<PLINT>(px.size());
    plcol0(seriesColours[loop]);
    plwidth(1.5);
    plerry(n, px.data(), lo.data(), hi.data());
    plstring(n, px.data(), py.data(), seriesSymbols[loop]);
    legendEntry(seriesNames[loop], PL_LEGEND_SYMBOL, seriesColours[loop], seriesSymbols[loop]);
  }

  PLFLT legendWidth = 0.0;
  PLFLT legendHeight = 0.0;
  plschr(0.0, 0.8);
  pllegend(&legendWidth, &legendHeight, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
           PL_POSITION_RIGHT | PL_POSITION_OUTSIDE, 0.02, 0.0, 0.05, kBackground,
           kForeground, 1, 0, 0, static_cast<PLINT>(texts.size()), opts.data(), 0.8, 1.0, 2.0,
           0.0, symbolColours.data(), texts.data(), nullptr, nullptr, nullptr, nullptr,
           lineColours.data(), lineStyles.data(), lineWidths.data(), symbolColours.data(),
           symbolScales.data(), symbolNumbers.data(), symbols.data());
  plend1();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec) || std::filesystem::file_size(file, ec) == 0) {
    return "PLplot wrote no " + file.string() + " (is the " +
           std::string(format == PlotFormat::kPng ? "pngcairo" : "svg") + " driver installed?)";
  }
  return {};
}

std::vector<std::filesystem::path> drawSweepPlots(const SweepPlotInput& input,
                                                  const std::filesystem::path& dir,
                                                  std::string& error) {
  std::vector<std::filesystem::path> files;
  const std::pair<SweepFigure, const char*> figures[] = {{SweepFigure::kRadius, "sweep_radius"},
                                                         {SweepFigure::kSpin, "sweep_spin"}};
  for (const auto& [figure, stem] : figures) {
    for (const auto& [format, ext] : {std::pair{PlotFormat::kPng, ".png"},
                                      std::pair{PlotFormat::kSvg, ".svg"}}) {
      const std::filesystem::path file = dir / (std::string(stem) + ext);
      std::error_code ec;
      std::filesystem::remove(file, ec);  // a stale figure must not pass for a new one
      error = drawSweepFigure(input, figure, format, file);
      if (!error.empty()) return {};
      files.push_back(file);
    }
  }
  return files;
}

}  // namespace ballcloth::device
