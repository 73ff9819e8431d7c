// A live time plot of a few channels (e.g. reference and measured Xc) drawn with QPainter.
// Why not QtCharts: at 200 Hz several plots each receive thousands of points per window;
// QLineSeries re-creates its geometry on every change and has no per-pixel decimation, while here
// each repaint decimates to min/max per pixel column and costs O(visible points) with no allocation
// per sample.
//
// The view shows the last windowSeconds() of data and follows the newest sample. Pause freezes the
// view (data keep arriving and are kept for historySeconds()); while paused, dragging pans. The
// mouse wheel zooms the time window; double-click resets zoom. Y is scaled to the visible data.
#pragma once

#include <QColor>
#include <QString>
#include <QWidget>
#include <deque>
#include <span>
#include <vector>

#include "widgets/plots/plot_axes.h"
#include "widgets/plots/repaint_limiter.h"

namespace ballcloth::widgets {

struct PlotChannel {
  QString name;  // legend and CSV column, e.g. tr("Xc reference")
  QColor color;
  Qt::PenStyle style = Qt::SolidLine;
  // > 0 for an angle that wraps round (360 for degrees in -180..180): a step of more than half of
  // it between two samples is the angle wrapping round and is drawn as a break, not as a line
  // across the plot.
  double wrapPeriod = 0.0;
};

class TimePlot : public QWidget {
  Q_OBJECT

 public:
  TimePlot(const QString& title, const QString& yLabel, std::vector<PlotChannel> channels,
           QWidget* parent = nullptr);

  int channelCount() const { return static_cast<int>(channels_.size()); }
  const PlotChannel& channel(int i) const { return channels_.at(i); }

  // One row per time: tS[r] with values[r * channelCount() + c] for channel c (NaN: no value).
  // Times must not decrease; a row older than the newest is dropped.
  void appendSamples(std::span<const double> tS, std::span<const double> values);
  void clear();

  std::size_t sampleCount() const { return t_.size(); }
  // Number of non-NaN points of channel c in the visible window.
  std::size_t visiblePointCount(int c) const;
  AxisRange visibleTimeRange() const;
  AxisRange visibleValueRange() const;

  bool isPaused() const { return paused_; }
  double windowSeconds() const { return windowS_; }
  double historySeconds() const { return historyS_; }
  void setHistorySeconds(double s);

  // Rows in the visible window: time then every channel. Header "t_s" then channel names.
  QStringList csvHeader() const;
  std::vector<std::vector<double>> visibleRows() const;
  // Writes the visible rows; empty string on success, else the error.
  QString exportCsv(const QString& path) const;

  // Tick labels and "t (s)" under the data; off for the upper plots of a stack sharing one axis.
  void setTimeAxisLabelsShown(bool shown);
  bool timeAxisLabelsShown() const { return timeLabels_; }
  // Where the title, legend and data go at the current size (the legend is never over the data).
  PlotLayout plotLayout() const;

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 public slots:
  void setPaused(bool paused);
  void setWindowSeconds(double s);
  // Shows [endS - windowSeconds(), endS] (while paused; when live the view follows the data).
  void setViewEnd(double endS);

 signals:
  void windowSecondsChanged(double s);
  void viewEndChanged(double endS);
  void pausedChanged(bool paused);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;

 private:
  std::size_t firstVisible(double t0) const;
  double viewEnd() const;
  void trimHistory();
  QString shownTitle() const;
  std::vector<LegendEntry> legendEntries() const;

  QString title_;
  QString yLabel_;
  std::vector<PlotChannel> channels_;
  std::deque<double> t_;
  std::vector<std::deque<double>> v_;  // per channel, parallel to t_
  double windowS_ = 10.0;
  double historyS_ = 300.0;
  bool paused_ = false;
  RepaintLimiter repaints_{*this};
  double pausedEndS_ = 0.0;
  double dragStartX_ = 0.0;
  double dragStartEndS_ = 0.0;
  bool timeLabels_ = true;
};

}  // namespace ballcloth::widgets
