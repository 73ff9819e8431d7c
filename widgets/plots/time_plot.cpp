#include "widgets/plots/time_plot.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <limits>

#include "widgets/plots/csv_table.h"

namespace ballcloth::widgets {

namespace {
constexpr double kMinWindowS = 0.5;
constexpr double kMaxWindowS = 300.0;
// Data heights (px) at the minimum and the preferred size: four plots and the orbit plot must
// share a 640 px screen with the menu and status bars.
constexpr double kMinDataHeight = 40.0;
constexpr double kPreferredDataHeight = 110.0;
}  // namespace

TimePlot::TimePlot(const QString& title, const QString& yLabel, std::vector<PlotChannel> channels,
                   QWidget* parent)
    : QWidget(parent),
      title_(title),
      yLabel_(yLabel),
      channels_(std::move(channels)),
      v_(channels_.size()) {
  setAttribute(Qt::WA_OpaquePaintEvent);
  setToolTip(tr("Wheel: zoom time. Drag while paused: pan. Double-click: reset zoom."));
}

void TimePlot::appendSamples(std::span<const double> tS, std::span<const double> values) {
  const std::size_t n = channels_.size();
  if (values.size() != tS.size() * n) return;  // malformed batch: nothing is half-appended
  for (std::size_t r = 0; r < tS.size(); ++r) {
    if (!std::isfinite(tS[r]) || (!t_.empty() && tS[r] < t_.back())) continue;
    t_.push_back(tS[r]);
    for (std::size_t c = 0; c < n; ++c) v_[c].push_back(values[r * n + c]);
  }
  trimHistory();
  if (!paused_) repaints_.request();
}

void TimePlot::clear() {
  t_.clear();
  for (auto& v : v_) v.clear();
  update();
}

void TimePlot::trimHistory() {
  if (t_.empty()) return;
  const double keepFrom = t_.back() - historyS_;
  while (!t_.empty() && t_.front() < keepFrom) {
    t_.pop_front();
    for (auto& v : v_) v.pop_front();
  }
}

void TimePlot::setHistorySeconds(double s) {
  historyS_ = std::clamp(s, kMinWindowS, 3600.0);
  trimHistory();
}

double TimePlot::viewEnd() const {
  if (paused_) return pausedEndS_;
  return t_.empty() ? windowS_ : std::max(t_.back(), windowS_);
}

AxisRange TimePlot::visibleTimeRange() const {
  const double end = viewEnd();
  return {end - windowS_, end};
}

std::size_t TimePlot::firstVisible(double t0) const {
  return static_cast<std::size_t>(std::lower_bound(t_.begin(), t_.end(), t0) - t_.begin());
}

std::size_t TimePlot::visiblePointCount(int c) const {
  const AxisRange tw = visibleTimeRange();
  std::size_t count = 0;
  for (std::size_t i = firstVisible(tw.lo); i < t_.size() && t_[i] <= tw.hi; ++i) {
    if (std::isfinite(v_.at(c)[i])) ++count;
  }
  return count;
}

AxisRange TimePlot::visibleValueRange() const {
  const AxisRange tw = visibleTimeRange();
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (std::size_t i = firstVisible(tw.lo); i < t_.size() && t_[i] <= tw.hi; ++i) {
    for (const auto& v : v_) {
      if (std::isfinite(v[i])) {
        lo = std::min(lo, v[i]);
        hi = std::max(hi, v[i]);
      }
    }
  }
  return paddedRange(lo, hi, 1.0);
}

QStringList TimePlot::csvHeader() const {
  QStringList h{QStringLiteral("t_s")};
  for (const auto& c : channels_) h << c.name;
  return h;
}

std::vector<std::vector<double>> TimePlot::visibleRows() const {
  const AxisRange tw = visibleTimeRange();
  std::vector<std::vector<double>> rows;
  for (std::size_t i = firstVisible(tw.lo); i < t_.size() && t_[i] <= tw.hi; ++i) {
    std::vector<double> row{t_[i]};
    for (const auto& v : v_) row.push_back(v[i]);
    rows.push_back(std::move(row));
  }
  return rows;
}

QString TimePlot::exportCsv(const QString& path) const {
  return writeCsv(path, csvHeader(), visibleRows());
}

void TimePlot::setPaused(bool paused) {
  if (paused == paused_) return;
  if (paused) pausedEndS_ = viewEnd();
  paused_ = paused;
  update();
  emit pausedChanged(paused_);
}

void TimePlot::setWindowSeconds(double s) {
  s = std::clamp(s, kMinWindowS, kMaxWindowS);
  if (s == windowS_) return;
  windowS_ = s;
  update();
  emit windowSecondsChanged(windowS_);
}

void TimePlot::setViewEnd(double endS) {
  if (!paused_ || endS == pausedEndS_) return;
  pausedEndS_ = endS;
  update();
  emit viewEndChanged(endS);
}

void TimePlot::setTimeAxisLabelsShown(bool shown) {
  if (shown == timeLabels_) return;
  timeLabels_ = shown;
  updateGeometry();
  update();
}

QString TimePlot::shownTitle() const { return paused_ ? title_ + tr(" (paused)") : title_; }

std::vector<LegendEntry> TimePlot::legendEntries() const {
  std::vector<LegendEntry> entries;
  for (const PlotChannel& c : channels_) entries.push_back({c.name, c.color, c.style});
  return entries;
}

PlotLayout TimePlot::plotLayout() const {
  return layoutPlot(rect(), font(), shownTitle(), legendEntries(), {.xTickLabels = timeLabels_});
}

QSize TimePlot::sizeHint() const {
  const double h =
      minimumPlotWidgetHeight(font(), kPreferredDataHeight, {.xTickLabels = timeLabels_});
  return {480, static_cast<int>(std::ceil(h))};
}

QSize TimePlot::minimumSizeHint() const {
  const double h = minimumPlotWidgetHeight(font(), kMinDataHeight, {.xTickLabels = timeLabels_});
  return {240, static_cast<int>(std::ceil(h))};
}

void TimePlot::paintEvent(QPaintEvent*) {
  repaints_.painted();
  QPainter p(this);
  p.fillRect(rect(), palette().window());
  const std::vector<LegendEntry> legend = legendEntries();
  const QString title = shownTitle();
  const PlotLayout layout = layoutPlot(rect(), font(), title, legend, {.xTickLabels = timeLabels_});
  const QRectF& area = layout.plot;
  const AxisRange tw = visibleTimeRange();
  const AxisRange yr = visibleValueRange();
  AxesStyle style;
  style.xTickLabels = timeLabels_;
  drawAxes(p, area, tw, yr, QString(), tr("t (s)"), yLabel_, style);
  drawPlotHeader(p, layout, title, legend, style);

  p.setClipRect(area);
  p.setRenderHint(QPainter::Antialiasing, true);
  const std::size_t first = firstVisible(tw.lo);
  const double xScale = area.width() / tw.span();
  const double yScale = area.height() / yr.span();
  for (std::size_t c = 0; c < channels_.size(); ++c) {
    // Decimate to one min/max pair per pixel column: what the eye can see of 200 Hz data, at a cost
    // bounded by the widget width rather than by the number of samples. A column whose values span
    // less than a pixel needs one vertex; stroking cost grows with the vertices.
    QPainterPath path;
    bool penDown = false;
    int column = std::numeric_limits<int>::min();
    double colMin = 0, colMax = 0, colFirst = 0, colLast = 0;
    auto flush = [&]() {
      if (column == std::numeric_limits<int>::min()) return;
      const double x = area.left() + column;
      auto y = [&](double v) { return area.bottom() - (v - yr.lo) * yScale; };
      const bool flat = (colMax - colMin) * yScale < 1.0;
      const double yStart = flat ? y(colLast) : y(colFirst);
      if (!penDown) {
        path.moveTo(x, yStart);
        penDown = true;
      } else {
        path.lineTo(x, yStart);
      }
      if (flat) return;
      path.lineTo(x, y(colMin));
      path.lineTo(x, y(colMax));
      path.lineTo(x, y(colLast));
    };
    const double wrap = channels_[c].wrapPeriod;
    double prev = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = first; i < t_.size() && t_[i] <= tw.hi; ++i) {
      const double v = v_[c][i];
      // A gap lifts the pen; so does an angle wrapping round (179 deg to -179 deg), which would
      // otherwise draw a line across the whole plot: the short way round is through the wrap.
      const bool wrapped = wrap > 0.0 && std::isfinite(prev) && std::abs(v - prev) > 0.5 * wrap;
      prev = v;
      if (!std::isfinite(v) || wrapped) {
        flush();
        column = std::numeric_limits<int>::min();
        penDown = false;
        if (!std::isfinite(v)) continue;
      }
      const int col = static_cast<int>((t_[i] - tw.lo) * xScale);
      if (col != column) {
        flush();
        column = col;
        colMin = colMax = colFirst = v;
      }
      colMin = std::min(colMin, v);
      colMax = std::max(colMax, v);
      colLast = v;
    }
    flush();
    // 1.6 px: a one-pixel line splits a step between two columns into two faint half-columns.
    p.setPen(QPen(channels_[c].color, 1.6, channels_[c].style));
    p.drawPath(path);
  }
}

void TimePlot::wheelEvent(QWheelEvent* event) {
  const int dy = event->angleDelta().y();
  if (dy != 0) setWindowSeconds(windowS_ * std::pow(0.8, dy / 120.0));
  event->accept();
}

void TimePlot::mousePressEvent(QMouseEvent* event) {
  dragStartX_ = event->position().x();
  dragStartEndS_ = viewEnd();
}

void TimePlot::mouseMoveEvent(QMouseEvent* event) {
  if (!paused_ || !(event->buttons() & Qt::LeftButton)) return;
  const QRectF area = plotLayout().plot;
  const double dt = (event->position().x() - dragStartX_) / area.width() * windowS_;
  setViewEnd(dragStartEndS_ - dt);
}

void TimePlot::mouseDoubleClickEvent(QMouseEvent*) { setWindowSeconds(10.0); }

}  // namespace ballcloth::widgets
