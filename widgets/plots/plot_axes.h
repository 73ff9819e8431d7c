// Axis ticks and frame drawing shared by the QPainter plots (TimePlot, OrbitPlot).
#pragma once

#include <QColor>
#include <QFont>
#include <QFontMetricsF>
#include <QRectF>
#include <QString>
#include <vector>

class QPainter;

namespace ballcloth::widgets {

struct AxisRange {
  double lo = 0.0;
  double hi = 1.0;
  double span() const { return hi - lo; }
};

// "Nice" tick positions: multiples of the finest 1, 2 or 5 times 10^n step that puts at most
// maxTicks of them in [lo, hi], or, when that leaves fewer than two, of the coarsest step that puts
// two there (an axis always gets two labels). Empty for an empty or non-finite range.
std::vector<double> niceTicks(double lo, double hi, int maxTicks);
// Grows a data range by a margin, and gives an empty or degenerate range a usable width.
AxisRange paddedRange(double lo, double hi, double minSpan);

struct AxesStyle {
  QColor background{250, 250, 250};
  QColor frame{90, 90, 90};
  QColor grid{225, 225, 225};
  QColor text{40, 40, 40};
  // Off for the upper plots of a stack that shares the bottom plot's time axis: grid lines only.
  bool xTickLabels = true;
};

// Draws title, frame, grid, tick labels and axis labels around plotArea; returns nothing since the
// caller already chose plotArea with plotAreaFor().
void drawAxes(QPainter& p, const QRectF& plotArea, const AxisRange& x, const AxisRange& y,
              const QString& title, const QString& xLabel, const QString& yLabel,
              const AxesStyle& style = {});
// The rectangle left for data inside a widget rectangle once margins for labels are taken.
QRectF plotAreaFor(const QRectF& widgetRect, const QFontMetricsF& fm);

// One legend item: a swatch of the curve's colour and pen style, then its name.
struct LegendEntry {
  QString name;
  QColor color;
  Qt::PenStyle style = Qt::SolidLine;
};

struct PlotLayoutOptions {
  bool xTickLabels = true;  // room under the data for tick labels and the x axis label
  bool square = false;      // equal scales: the largest square, centred, as the data area
};

// Where the parts of a plot go inside its widget. The header (title at the left, legend right
// aligned) sits above the data area and never over it: when title and legend do not fit on one
// row the legend moves to rows of its own and the data area shrinks instead; a square data area
// takes the legend as a column beside it when the width it leaves to spare holds one.
struct PlotLayout {
  QRectF header;                      // the title row and any legend rows under it
  QPointF titleBaseline;              // where the (bold) title is drawn
  QRectF legend;                      // bounding box of the legend entries; empty without entries
  std::vector<QRectF> legendEntries;  // per entry: swatch then name
  QRectF plot;                        // the data area
};

PlotLayout layoutPlot(const QRectF& widgetRect, const QFont& font, const QString& title,
                      const std::vector<LegendEntry>& legend,
                      const PlotLayoutOptions& options = {});
// Title and legend of a layout made by layoutPlot() with the same font, title and entries.
void drawPlotHeader(QPainter& p, const PlotLayout& layout, const QString& title,
                    const std::vector<LegendEntry>& legend, const AxesStyle& style = {});
// The smallest widget height that leaves plotHeight for data under a one-row header.
double minimumPlotWidgetHeight(const QFont& font, double plotHeight,
                               const PlotLayoutOptions& options = {});

}  // namespace ballcloth::widgets
