#include "widgets/plots/repaint_limiter.h"

#include <QWidget>

namespace ballcloth::widgets {

RepaintLimiter::RepaintLimiter(QWidget& widget, int intervalMs)
    : widget_(widget), intervalMs_(intervalMs) {
  timer_.setSingleShot(true);
  QObject::connect(&timer_, &QTimer::timeout, &widget_, [this] { widget_.update(); });
}

void RepaintLimiter::request() {
  if (timer_.isActive()) return;  // a repaint is already on its way
  const qint64 since = lastPaint_.isValid() ? lastPaint_.elapsed() : intervalMs_;
  if (since >= intervalMs_) {
    widget_.update();
  } else {
    timer_.start(static_cast<int>(intervalMs_ - since));
  }
}

void RepaintLimiter::painted() { lastPaint_.start(); }

}  // namespace ballcloth::widgets
