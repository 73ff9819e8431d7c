// The XY orbit plot: reference Xcr against the measured contact point in cloth coordinates (mm),
// and, while a feedback loop runs, the contact path it commands (dashed), each with a tail of the
// last tailSeconds() that fades with age, on equal axis scales so a circle looks round. The
// measured point is one of the three estimates (docs/model.md section 5.7), the fused one unless
// the operator picks another from the plot's context menu; the title carries the slip indicator of
// the latest sample that has one. QPainter rather than QtCharts: a fading tail needs a colour per
// segment, which QLineSeries lacks. Pause freezes the picture; the wheel zooms about the origin;
// double-click returns to auto range.
#pragma once

#include <QWidget>
class QMenu;
#include <deque>
#include <span>
#include <vector>

#include "device/recording/contact_estimate.h"
#include "widgets/plots/plot_axes.h"
#include "widgets/plots/plot_sample.h"
#include "widgets/plots/repaint_limiter.h"

namespace ballcloth::widgets {

class OrbitPlot : public QWidget {
  Q_OBJECT

 public:
  explicit OrbitPlot(QWidget* parent = nullptr);

  // Uses tS, XcrMm, the shown estimate, XccMm and slipIndicator of each sample; times must not
  // decrease.
  void appendSamples(std::span<const PlotSample> samples);
  void clear();

  double tailSeconds() const { return tailS_; }
  void setTailSeconds(double s);
  bool isPaused() const { return paused_; }
  // Which estimate is drawn as the measured orbit.
  device::ContactEstimate estimate() const { return estimate_; }

  // Samples inside the visible tail, and how many of them carry a reference / a measured point /
  // a command.
  std::size_t visibleCount() const;
  std::size_t visibleReferenceCount() const;
  std::size_t visibleMeasuredCount() const;
  std::size_t visibleCommandCount() const;
  AxisRange range() const;  // the square range shown on both axes, mm

  // Visible tail as rows t_s, Xcr_mm, Ycr_mm, the shown estimate's columns under the session's
  // names (Xcf_mm, Ycf_mm | Xce_mm, Yce_mm | Xck_mm, Yck_mm), and Xcc_mm, Ycc_mm (the commanded
  // path, empty where a row has none) while that curve is in view; empty string on success.
  QString exportCsv(const QString& path) const;

  // Where the title, legend and the square data area go at the current size.
  PlotLayout plotLayout() const;
  // The legend's entries: reference Xcr, the measured estimate, and the commanded Xc while one is
  // in view.
  std::vector<LegendEntry> legendEntries() const;
  // The title as drawn: with the slip indicator and "(paused)" when they apply.
  QString shownTitle() const;

  // The context menu's entry and the legend's name for each estimate.
  static QString estimateMenuText(device::ContactEstimate e);
  static QString estimateLegendText(device::ContactEstimate e);

  QSize sizeHint() const override { return {360, 360}; }
  QSize minimumSizeHint() const override;

 public slots:
  void setPaused(bool paused);
  void setZoom(double factor);  // 1 = auto range; 2 shows half the span
  void setEstimate(ballcloth::device::ContactEstimate e);

 signals:
  void pausedChanged(bool paused);
  void estimateChanged(ballcloth::device::ContactEstimate e);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void contextMenuEvent(QContextMenuEvent* event) override;

 private:
  std::deque<PlotSample>::const_iterator firstVisible() const;
  std::size_t visibleFiniteCount(Eigen::Vector2d PlotSample::*field) const;
  double viewEnd() const;
  Eigen::Vector2d PlotSample::*measuredField() const;

  std::deque<PlotSample> samples_;
  double tailS_ = 3.0;
  bool paused_ = false;
  RepaintLimiter repaints_{*this};
  double pausedEndS_ = 0.0;
  double zoom_ = 1.0;
  device::ContactEstimate estimate_ = device::ContactEstimate::kFused;
  QMenu* menu_ = nullptr;
};

}  // namespace ballcloth::widgets
