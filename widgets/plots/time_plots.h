// The stack of live time plots under the orbit plot: Xc and Yc (reference vs measured, mm), spin
// rate vs target (deg/s) and the ball's Euler angles (deg), on one shared time axis: pausing or
// zooming one plot pauses or zooms them all.
#pragma once

#include <QWidget>
#include <span>

#include "widgets/plots/plot_sample.h"

namespace ballcloth::widgets {

class TimePlot;

class TimePlots : public QWidget {
  Q_OBJECT

 public:
  explicit TimePlots(QWidget* parent = nullptr);

  void appendSamples(std::span<const PlotSample> samples);
  void clear();

  TimePlot* xcPlot() const { return xc_; }
  TimePlot* ycPlot() const { return yc_; }
  TimePlot* spinPlot() const { return spin_; }
  TimePlot* eulerPlot() const { return euler_; }

  bool isPaused() const;
  // Visible window of all plots: t_s and every channel of every plot, one row per sample time.
  QString exportCsv(const QString& path) const;

 public slots:
  void setPaused(bool paused);
  void setWindowSeconds(double s);

 signals:
  void pausedChanged(bool paused);

 private:
  TimePlot* xc_;
  TimePlot* yc_;
  TimePlot* spin_;
  TimePlot* euler_;
};

}  // namespace ballcloth::widgets
