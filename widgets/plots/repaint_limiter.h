// Keeps a live plot's repaints to a rate the eye needs (25 per second by default) however often
// its data arrive: the rows come in batches every 20 ms, and each repaint of a plot strokes its
// curves on the UI thread, which on a busy PC is the thread the operator waits for. A request
// within the interval after the last paint is served when the interval has passed; requests in
// between merge into that one.
#pragma once

#include <QElapsedTimer>
#include <QTimer>

class QWidget;

namespace ballcloth::widgets {

class RepaintLimiter {
 public:
  static constexpr int kDefaultIntervalMs = 40;

  explicit RepaintLimiter(QWidget& widget, int intervalMs = kDefaultIntervalMs);

  // The data changed: repaint now, or as soon as the interval since the last paint has passed.
  void request();
  // Call from paintEvent(): a paint happened.
  void painted();

 private:
  QWidget& widget_;
  int intervalMs_;
  QElapsedTimer lastPaint_;
  QTimer timer_;
};

}  // namespace ballcloth::widgets
