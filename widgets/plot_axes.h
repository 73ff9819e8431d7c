// Axis ticks and frame drawing shared by the QPainter plots (TimePlot, OrbitPlot).
#pragma once

#include <QColor>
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
};

// Draws title, frame, grid, tick labels and axis labels around plotArea; returns nothing since the
// caller already chose plotArea with plotAreaFor().
void drawAxes(QPainter& p, const QRectF& plotArea, const AxisRange& x, const AxisRange& y,
              const QString& title, const QString& xLabel, const QString& yLabel,
              const AxesStyle& style = {});
// The rectangle left for data inside a widget rectangle once margins for labels are taken.
QRectF plotAreaFor(const QRectF& widgetRect, const QFontMetricsF& fm);

}  // namespace ballcloth::widgets
