// The XY orbit plot: reference Xcr against measured Xce in cloth coordinates (mm), and, while a
// feedback loop runs, the contact path it commands (dashed), each with a tail
// of the last tailSeconds() that fades with age, on equal axis scales so a circle looks round.
// QPainter rather than QtCharts: a fading tail needs a colour per segment, which QLineSeries lacks.
// Pause freezes the picture; the wheel zooms about the origin; double-click returns to auto range.
#pragma once

#include <QWidget>
#include <deque>
#include <span>
#include <vector>

#include "widgets/plots/plot_axes.h"
#include "widgets/plots/plot_sample.h"
#include "widgets/plots/repaint_limiter.h"

namespace ballcloth::widgets {

class OrbitPlot : public QWidget {
  Q_OBJECT

 public:
  explicit OrbitPlot(QWidget* parent = nullptr);

  // Uses tS, XcrMm, XceMm and XccMm of each sample; times must not decrease.
  void appendSamples(std::span<const PlotSample> samples);
  void clear();

  double tailSeconds() const { return tailS_; }
  void setTailSeconds(double s);
  bool isPaused() const { return paused_; }

  // Samples inside the visible tail, and how many of them carry a reference / a measured point /
  // a command.
  std::size_t visibleCount() const;
  std::size_t visibleReferenceCount() const;
  std::size_t visibleMeasuredCount() const;
  std::size_t visibleCommandCount() const;
  AxisRange range() const;  // the square range shown on both axes, mm

  // Visible tail as rows t_s, Xcr_mm, Ycr_mm, Xce_mm, Yce_mm, and Xcc_mm, Ycc_mm (the commanded
  // path, empty where a row has none) while that curve is in view; empty string on success.
  QString exportCsv(const QString& path) const;

  // Where the title, legend and the square data area go at the current size.
  PlotLayout plotLayout() const;
  // The legend's entries: reference Xcr, measured Xce, and the commanded Xc while one is in view.
  std::vector<LegendEntry> legendEntries() const;

  QSize sizeHint() const override { return {360, 360}; }
  QSize minimumSizeHint() const override;

 public slots:
  void setPaused(bool paused);
  void setZoom(double factor);  // 1 = auto range; 2 shows half the span

 signals:
  void pausedChanged(bool paused);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;

 private:
  std::deque<PlotSample>::const_iterator firstVisible() const;
  std::size_t visibleFiniteCount(Eigen::Vector2d PlotSample::*field) const;
  double viewEnd() const;
  QString shownTitle() const;

  std::deque<PlotSample> samples_;
  double tailS_ = 3.0;
  bool paused_ = false;
  RepaintLimiter repaints_{*this};
  double pausedEndS_ = 0.0;
  double zoom_ = 1.0;
};

}  // namespace ballcloth::widgets
