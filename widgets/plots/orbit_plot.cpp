#include "widgets/plots/orbit_plot.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPolygonF>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <vector>

#include "widgets/plots/csv_table.h"

namespace ballcloth::widgets {

namespace {
const QColor kReference(30, 150, 60);
const QColor kMeasured(200, 50, 170);
const QColor kCommand(230, 130, 20);
constexpr double kMinSpanMm = 10.0;
constexpr double kMinDataSide = 100.0;  // px
}  // namespace

OrbitPlot::OrbitPlot(QWidget* parent) : QWidget(parent) {
  setAttribute(Qt::WA_OpaquePaintEvent);
  setToolTip(tr("Wheel: zoom. Double-click: automatic range."));
}

void OrbitPlot::appendSamples(std::span<const PlotSample> samples) {
  for (const PlotSample& s : samples) {
    if (!std::isfinite(s.tS) || (!samples_.empty() && s.tS < samples_.back().tS)) continue;
    samples_.push_back(s);
  }
  // Keep the tail only, except while paused: then the frozen picture must stay complete.
  if (!paused_ && !samples_.empty()) {
    const double keepFrom = samples_.back().tS - tailS_;
    while (!samples_.empty() && samples_.front().tS < keepFrom) samples_.pop_front();
  }
  if (!paused_) repaints_.request();
}

void OrbitPlot::clear() {
  samples_.clear();
  update();
}

void OrbitPlot::setTailSeconds(double s) {
  tailS_ = std::clamp(s, 0.1, 60.0);
  update();
}

double OrbitPlot::viewEnd() const {
  if (paused_) return pausedEndS_;
  return samples_.empty() ? 0.0 : samples_.back().tS;
}

std::deque<PlotSample>::const_iterator OrbitPlot::firstVisible() const {
  const double t0 = viewEnd() - tailS_;
  return std::lower_bound(samples_.begin(), samples_.end(), t0,
                          [](const PlotSample& s, double t) { return s.tS < t; });
}

std::size_t OrbitPlot::visibleCount() const {
  const double end = viewEnd();
  std::size_t n = 0;
  for (auto it = firstVisible(); it != samples_.end() && it->tS <= end; ++it) ++n;
  return n;
}

std::size_t OrbitPlot::visibleFiniteCount(Eigen::Vector2d PlotSample::*field) const {
  const double end = viewEnd();
  std::size_t n = 0;
  for (auto it = firstVisible(); it != samples_.end() && it->tS <= end; ++it) {
    n += ((*it).*field).allFinite() ? 1 : 0;
  }
  return n;
}

std::size_t OrbitPlot::visibleReferenceCount() const { return visibleFiniteCount(&PlotSample::XcrMm); }

std::size_t OrbitPlot::visibleMeasuredCount() const { return visibleFiniteCount(&PlotSample::XceMm); }

std::size_t OrbitPlot::visibleCommandCount() const { return visibleFiniteCount(&PlotSample::XccMm); }

AxisRange OrbitPlot::range() const {
  double m = 0.0;
  const double end = viewEnd();
  for (auto it = firstVisible(); it != samples_.end() && it->tS <= end; ++it) {
    for (const Eigen::Vector2d* p : {&it->XcrMm, &it->XceMm, &it->XccMm}) {
      if (p->allFinite()) m = std::max(m, p->cwiseAbs().maxCoeff());
    }
  }
  const double half = std::max(m * 1.15, kMinSpanMm / 2) / zoom_;
  return {-half, half};
}

QString OrbitPlot::exportCsv(const QString& path) const {
  // The commanded path's columns only when its curve is in view, as its legend entry.
  const bool withCommand = visibleCommandCount() > 0;
  std::vector<std::vector<double>> rows;
  const double end = viewEnd();
  for (auto it = firstVisible(); it != samples_.end() && it->tS <= end; ++it) {
    rows.push_back({it->tS, it->XcrMm.x(), it->XcrMm.y(), it->XceMm.x(), it->XceMm.y()});
    if (withCommand) rows.back().insert(rows.back().end(), {it->XccMm.x(), it->XccMm.y()});
  }
  QStringList header{"t_s", "Xcr_mm", "Ycr_mm", "Xce_mm", "Yce_mm"};
  if (withCommand) header << "Xcc_mm" << "Ycc_mm";
  return writeCsv(path, header, rows);
}

void OrbitPlot::setPaused(bool paused) {
  if (paused == paused_) return;
  if (paused) pausedEndS_ = viewEnd();
  paused_ = paused;
  update();
  emit pausedChanged(paused_);
}

void OrbitPlot::setZoom(double factor) {
  zoom_ = std::clamp(factor, 0.1, 50.0);
  update();
}

QString OrbitPlot::shownTitle() const {
  const QString title = tr("Contact point orbit");
  return paused_ ? title + tr(" (paused)") : title;
}

std::vector<LegendEntry> OrbitPlot::legendEntries() const {
  std::vector<LegendEntry> entries = {{tr("reference Xcr"), kReference},
                                      {tr("measured Xce"), kMeasured}};
  // The corrected command only while a feedback loop's rows are in view.
  if (visibleCommandCount() > 0) {
    entries.push_back({tr("commanded Xc"), kCommand, Qt::DashLine});
  }
  return entries;
}

PlotLayout OrbitPlot::plotLayout() const {
  // Equal scales: the data area is the largest square, centred, under the header.
  return layoutPlot(rect(), font(), shownTitle(), legendEntries(), {.square = true});
}

QSize OrbitPlot::minimumSizeHint() const {
  return {200, static_cast<int>(std::ceil(minimumPlotWidgetHeight(font(), kMinDataSide)))};
}

void OrbitPlot::paintEvent(QPaintEvent*) {
  repaints_.painted();
  QPainter p(this);
  p.fillRect(rect(), palette().window());
  const std::vector<LegendEntry> legend = legendEntries();
  const QString title = shownTitle();
  const PlotLayout layout = layoutPlot(rect(), font(), title, legend, {.square = true});
  const QRectF& area = layout.plot;
  const AxisRange r = range();
  drawAxes(p, area, r, r, QString(), tr("Xc (mm)"), tr("Yc (mm)"));
  drawPlotHeader(p, layout, title, legend);

  p.setClipRect(area);
  p.setRenderHint(QPainter::Antialiasing, true);
  auto toPx = [&](const Eigen::Vector2d& v) {
    return QPointF(area.left() + (v.x() - r.lo) / r.span() * area.width(),
                   area.bottom() - (v.y() - r.lo) / r.span() * area.height());
  };
  const double end = viewEnd();
  const auto first = firstVisible();
  // Each segment's alpha falls linearly with its age over the tail, so the newest motion stands
  // out. Segments are drawn as polylines of kFadeSteps alpha levels (one stroke per level, flat
  // caps and bevel joins), and points closer than half a pixel to the last one drawn are merged:
  // a stroke per 200 Hz segment with round caps cost most of the UI thread's time.
  constexpr int kFadeSteps = 12;
  auto drawTail = [&](const QColor& base, Eigen::Vector2d PlotSample::*field, Qt::PenStyle style) {
    QPolygonF run;
    int runLevel = -1;
    auto flushRun = [&] {
      if (run.size() >= 2) {
        QColor c = base;
        c.setAlphaF(std::clamp((runLevel + 1.0) / kFadeSteps, 0.05, 1.0));
        // One-pixel cosmetic pens: the raster engine's fast line path. A wider pen is stroked into
        // a polygon and filled, and Qt fills large polygons on its own thread pool, which the UI
        // thread then waits for: on a busy PC that wait was the longest the UI thread was held.
        QPen pen(c, 1.0, style, Qt::FlatCap, Qt::BevelJoin);
        pen.setCosmetic(true);
        if (style == Qt::DashLine) pen.setDashPattern({6.0, 3.0});
        p.setPen(pen);
        p.drawPolyline(run);
      }
      run.clear();
    };
    const PlotSample* last = nullptr;
    for (auto it = first; it != samples_.end() && it->tS <= end; ++it) {
      const Eigen::Vector2d& v = (*it).*field;
      if (!v.allFinite()) {  // a gap: lift the pen
        flushRun();
        runLevel = -1;
        continue;
      }
      const QPointF px = toPx(v);
      const double age = std::clamp(1.0 - (end - it->tS) / tailS_, 0.0, 1.0);
      const int level = std::min(kFadeSteps - 1, static_cast<int>(age * kFadeSteps));
      if (level != runLevel && !run.isEmpty()) {
        const QPointF joint = run.back();  // the new level starts where the old one ended
        flushRun();
        run << joint;
      }
      runLevel = level;
      if (run.isEmpty() || std::abs(px.x() - run.back().x()) + std::abs(px.y() - run.back().y()) >= 0.5) {
        run << px;
      }
      last = &*it;
    }
    flushRun();
    if (last != nullptr) {  // the current point
      p.setPen(Qt::NoPen);
      p.setBrush(base);
      p.drawEllipse(toPx((*last).*field), 4.5, 4.5);
    }
  };
  // The command first, dashed, so the reference and the measured orbit stay on top of it.
  drawTail(kCommand, &PlotSample::XccMm, Qt::DashLine);
  drawTail(kReference, &PlotSample::XcrMm, Qt::SolidLine);
  drawTail(kMeasured, &PlotSample::XceMm, Qt::SolidLine);
}

void OrbitPlot::wheelEvent(QWheelEvent* event) {
  const int dy = event->angleDelta().y();
  if (dy != 0) setZoom(zoom_ * std::pow(1.25, dy / 120.0));
  event->accept();
}

void OrbitPlot::mouseDoubleClickEvent(QMouseEvent*) { setZoom(1.0); }

}  // namespace ballcloth::widgets
