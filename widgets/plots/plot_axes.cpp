#include "widgets/plots/plot_axes.h"

#include <QPainter>
#include <algorithm>
#include <cmath>

namespace ballcloth::widgets {

namespace {

// The 1-2-5 step n places below or above 10^e: steps(e, 0) = 1e, 1 -> 2e, 2 -> 5e, 3 -> 10e ...
double niceStep(int index) {
  static constexpr double kMant[3] = {1.0, 2.0, 5.0};
  const int e = index >= 0 ? index / 3 : -((-index + 2) / 3);
  return kMant[index - 3 * e] * std::pow(10.0, e);
}

int tickCount(double lo, double hi, double step) {
  return static_cast<int>(std::floor(hi / step + 1e-9) - std::ceil(lo / step - 1e-9)) + 1;
}

// Legend geometry in units of the font height h: a swatch line, the gap to its name, the gap
// between entries and the least gap between the title and the legend on a shared row.
constexpr double kSwatchH = 1.6;
constexpr double kSwatchGapH = 0.3;
constexpr double kEntryGapH = 0.8;
constexpr double kTitleGapH = 1.0;
constexpr double kHeaderLeftH = 0.4;
constexpr double kRowH = 1.25;
constexpr double kHeaderTopH = 0.15;
constexpr double kHeaderGapH = 0.3;
constexpr double kRightH = 0.8;

double leftMargin(const QFontMetricsF& fm) {
  return fm.horizontalAdvance(QStringLiteral("-0000.0")) + fm.height() * 1.6;
}

double bottomMargin(const QFontMetricsF& fm, bool xTickLabels) {
  return fm.height() * (xTickLabels ? 2.6 : 0.5);
}

QFont boldFont(const QFont& font) {
  QFont bold = font;
  bold.setBold(true);
  return bold;
}

}  // namespace

std::vector<double> niceTicks(double lo, double hi, int maxTicks) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi) || maxTicks < 2) return ticks;
  // The finest 1-2-5 step that gives at most maxTicks ticks; if the range then holds fewer than two
  // (a short range between two coarse multiples), the coarsest step that gives two.
  int index = 3 * static_cast<int>(std::floor(std::log10((hi - lo) / (maxTicks - 1)))) - 3;
  while (tickCount(lo, hi, niceStep(index)) > maxTicks) ++index;
  while (tickCount(lo, hi, niceStep(index)) < 2) --index;
  const double step = niceStep(index);
  const double first = std::ceil(lo / step - 1e-9);
  const int n = tickCount(lo, hi, step);
  for (int k = 0; k < n; ++k) {
    const double t = (first + k) * step;
    ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  }
  return ticks;
}

AxisRange paddedRange(double lo, double hi, double minSpan) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || hi < lo) return {-minSpan / 2, minSpan / 2};
  const double mid = (lo + hi) / 2;
  const double half = std::max((hi - lo) * 0.55, minSpan / 2);
  return {mid - half, mid + half};
}

QRectF plotAreaFor(const QRectF& r, const QFontMetricsF& fm) {
  const double h = fm.height();
  return r.adjusted(leftMargin(fm), h * 1.6, -h * kRightH, -bottomMargin(fm, true));
}

PlotLayout layoutPlot(const QRectF& r, const QFont& font, const QString& title,
                      const std::vector<LegendEntry>& legend, const PlotLayoutOptions& options) {
  const QFontMetricsF fm(font);
  const double h = fm.height();
  // The header spans the widget (over the y tick labels too); the data area keeps its margins.
  const double headerLeft = r.left() + h * kHeaderLeftH;
  const double left = r.left() + leftMargin(fm);
  const double right = r.right() - h * kRightH;
  const double headerWidth = std::max(0.0, right - headerLeft);
  const double width = std::max(0.0, right - left);
  const double rowH = h * kRowH;
  PlotLayout out;

  std::vector<double> widths;
  double legendWidth = 0.0;
  double widest = 0.0;
  for (const LegendEntry& e : legend) {
    widths.push_back(h * (kSwatchH + kSwatchGapH) + fm.horizontalAdvance(e.name));
    legendWidth += widths.back() + (widths.size() > 1 ? h * kEntryGapH : 0.0);
    widest = std::max(widest, widths.back());
  }
  const double titleWidth = QFontMetricsF(boldFont(font)).horizontalAdvance(title);
  const double top = r.top() + h * kHeaderTopH;
  out.titleBaseline = QPointF(headerLeft, top + (rowH + fm.ascent() - fm.descent()) / 2);
  const double plotBottom = r.bottom() - bottomMargin(fm, options.xTickLabels);
  auto dataArea = [&](double headerRows) {
    const double plotTop = top + headerRows * rowH + h * kHeaderGapH;
    return QRectF(left, plotTop, width, std::max(0.0, plotBottom - plotTop));
  };
  auto placeEntry = [&](std::size_t i, const QRectF& box) {
    out.legendEntries[i] = box;
    out.legend = out.legend.isNull() ? box : out.legend.united(box);
  };
  out.legendEntries.resize(legend.size());

  const bool sharesTitleRow = titleWidth + h * kTitleGapH + legendWidth <= headerWidth;
  if (options.square && !legend.empty() && !sharesTitleRow) {
    // A square leaves width to spare beside it: a column of entries there costs no data height.
    const QRectF area = dataArea(1.0);
    const double side = std::min(area.width() - widest - h * kTitleGapH, area.height());
    if (side >= std::min(area.width(), area.height()) * 0.75) {
      const double x0 = area.left() + (area.width() - side - h * kTitleGapH - widest) / 2;
      out.plot = QRectF(x0, area.top(), side, side);
      for (std::size_t i = 0; i < legend.size(); ++i) {
        placeEntry(i, QRectF(out.plot.right() + h * kTitleGapH,
                             area.top() + static_cast<double>(i) * rowH, widths[i], rowH));
      }
      out.header = QRectF(headerLeft, top, headerWidth, rowH);
      return out;
    }
  }

  // Rows of entries, each right aligned: with the title when everything fits on one row, else
  // packed greedily on rows under the title.
  std::vector<std::vector<std::size_t>> rows;
  if (!legend.empty()) {
    rows.emplace_back();
    double used = 0.0;
    for (std::size_t i = 0; i < legend.size(); ++i) {
      const double need = widths[i] + (rows.back().empty() ? 0.0 : h * kEntryGapH);
      if (!sharesTitleRow && !rows.back().empty() && used + need > headerWidth) {
        rows.emplace_back();
        rows.back().push_back(i);
        used = widths[i];
        continue;
      }
      rows.back().push_back(i);
      used += need;
    }
  }
  const std::size_t firstLegendRow = sharesTitleRow ? 0 : 1;
  for (std::size_t row = 0; row < rows.size(); ++row) {
    double x = right;
    const double y = top + static_cast<double>(row + firstLegendRow) * rowH;
    for (auto it = rows[row].rbegin(); it != rows[row].rend(); ++it) {
      x -= widths[*it];
      placeEntry(*it, QRectF(x, y, widths[*it], rowH));
      x -= h * kEntryGapH;
    }
  }
  const std::size_t headerRows = std::max<std::size_t>(1, rows.size() + firstLegendRow);
  out.header = QRectF(headerLeft, top, headerWidth, static_cast<double>(headerRows) * rowH);
  out.plot = dataArea(static_cast<double>(headerRows));
  if (options.square) {
    const double side = std::min(out.plot.width(), out.plot.height());
    out.plot = QRectF(out.plot.left() + (out.plot.width() - side) / 2, out.plot.top(), side, side);
  }
  return out;
}

void drawPlotHeader(QPainter& p, const PlotLayout& layout, const QString& title,
                    const std::vector<LegendEntry>& legend, const AxesStyle& style) {
  p.save();
  const QFont base = p.font();
  const QFontMetricsF fm(base);
  const double h = fm.height();
  p.setFont(boldFont(base));
  p.setPen(style.text);
  p.drawText(layout.titleBaseline, title);
  p.setFont(base);
  // Swatches without antialiasing: the legend shows each curve's exact colour.
  p.setRenderHint(QPainter::Antialiasing, false);
  for (std::size_t i = 0; i < legend.size() && i < layout.legendEntries.size(); ++i) {
    const QRectF& box = layout.legendEntries[i];
    const double y = std::round(box.center().y());
    QPen pen(legend[i].color, 3.0, legend[i].style, Qt::FlatCap);
    if (legend[i].style == Qt::DashLine) pen.setDashPattern({2.0, 1.0});  // the curve's dash length
    p.setPen(pen);
    p.drawLine(QPointF(box.left(), y), QPointF(box.left() + h * kSwatchH, y));
    p.setPen(style.text);
    p.drawText(QPointF(box.left() + h * (kSwatchH + kSwatchGapH),
                       box.center().y() + (fm.ascent() - fm.descent()) / 2),
               legend[i].name);
  }
  p.restore();
}

double minimumPlotWidgetHeight(const QFont& font, double plotHeight,
                               const PlotLayoutOptions& options) {
  const QFontMetricsF fm(font);
  const double h = fm.height();
  return h * (kHeaderTopH + kRowH + kHeaderGapH) + plotHeight +
         bottomMargin(fm, options.xTickLabels);
}

void drawAxes(QPainter& p, const QRectF& area, const AxisRange& x, const AxisRange& y,
              const QString& title, const QString& xLabel, const QString& yLabel,
              const AxesStyle& style) {
  const QFontMetricsF fm(p.font());
  const double h = fm.height();
  p.save();
  const QFont baseFont = p.font();
  p.fillRect(area, style.background);
  auto toX = [&](double v) { return area.left() + (v - x.lo) / x.span() * area.width(); };
  auto toY = [&](double v) { return area.bottom() - (v - y.lo) / y.span() * area.height(); };

  p.setPen(style.text);
  for (double t : niceTicks(x.lo, x.hi, std::max(2, static_cast<int>(area.width() / 70)))) {
    const double px = toX(t);
    p.setPen(style.grid);
    p.drawLine(QPointF(px, area.top()), QPointF(px, area.bottom()));
    if (!style.xTickLabels) continue;
    p.setPen(style.text);
    const QString s = QString::number(t, 'g', 6);
    p.drawText(QPointF(px - fm.horizontalAdvance(s) / 2, area.bottom() + h), s);
  }
  for (double t : niceTicks(y.lo, y.hi, std::max(2, static_cast<int>(area.height() / 35)))) {
    const double py = toY(t);
    p.setPen(style.grid);
    p.drawLine(QPointF(area.left(), py), QPointF(area.right(), py));
    p.setPen(style.text);
    const QString s = QString::number(t, 'g', 6);
    p.drawText(QPointF(area.left() - fm.horizontalAdvance(s) - h * 0.3, py + fm.ascent() / 2.5), s);
  }
  p.setPen(style.frame);
  p.setBrush(Qt::NoBrush);
  p.drawRect(area);

  p.setPen(style.text);
  if (!title.isEmpty()) {
    p.setFont(boldFont(baseFont));
    p.drawText(QPointF(area.left(), area.top() - h * 0.45), title);
    p.setFont(baseFont);
  }
  if (style.xTickLabels) {
    p.drawText(
        QPointF(area.center().x() - fm.horizontalAdvance(xLabel) / 2, area.bottom() + 2.1 * h),
        xLabel);
  }
  // A short plot elides its vertical label rather than letting it run into its neighbours.
  const QString shownY = fm.elidedText(yLabel, Qt::ElideRight, std::max(area.height() + h, h));
  p.translate(area.left() - fm.horizontalAdvance(QStringLiteral("-0000.0")) - h * 0.6,
              area.center().y() + fm.horizontalAdvance(shownY) / 2);
  p.rotate(-90);
  p.drawText(QPointF(0, 0), shownY);
  p.restore();
}

}  // namespace ballcloth::widgets
