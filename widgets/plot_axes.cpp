#include "widgets/plot_axes.h"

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
  const double left = fm.horizontalAdvance(QStringLiteral("-0000.0")) + h * 1.6;
  return r.adjusted(left, h * 1.6, -h * 0.8, -h * 2.6);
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
  QFont bold = p.font();
  bold.setBold(true);
  p.setFont(bold);
  p.drawText(QPointF(area.left(), area.top() - h * 0.45), title);
  p.setFont(baseFont);
  p.drawText(QPointF(area.center().x() - fm.horizontalAdvance(xLabel) / 2, area.bottom() + 2.1 * h),
             xLabel);
  p.translate(area.left() - fm.horizontalAdvance(QStringLiteral("-0000.0")) - h * 0.6,
              area.center().y() + fm.horizontalAdvance(yLabel) / 2);
  p.rotate(-90);
  p.drawText(QPointF(0, 0), yLabel);
  p.restore();
}

}  // namespace ballcloth::widgets
