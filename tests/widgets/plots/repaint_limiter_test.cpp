// A plot fed faster than it needs repaints at most once per interval, and a change is never left
// unpainted: the last request is served once the interval has passed.
#include "widgets/plots/repaint_limiter.h"

#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <QTest>
#include <QWidget>

namespace ballcloth::widgets {
namespace {

class CountingWidget : public QWidget {
 public:
  RepaintLimiter limiter{*this, 40};
  int paints = 0;

 protected:
  void paintEvent(QPaintEvent*) override {
    limiter.painted();
    ++paints;
  }
};

TEST(RepaintLimiter, RequestsFasterThanTheIntervalMergeAndTheLastIsPainted) {
  CountingWidget w;
  w.resize(200, 100);
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  QTest::qWait(50);
  const int before = w.paints;
  QElapsedTimer clock;
  clock.start();
  for (int i = 0; i < 200; ++i) {
    w.limiter.request();
    QCoreApplication::processEvents();
    QTest::qSleep(1);
  }
  const qint64 elapsedMs = clock.elapsed();
  const int during = w.paints - before;
  // One paint per started 40 ms at most, however the machine kept up, beside the few the window
  // system asks for on its own (activation, exposure); unlimited, each of the 200 requests paints.
  EXPECT_LE(during, elapsedMs / 40 + 10) << "over " << elapsedMs << " ms";
  EXPECT_GE(during, 1);
  // The last request is not lost: it is painted once the interval has passed.
  const int painted = w.paints;
  w.limiter.request();
  EXPECT_TRUE(QTest::qWaitFor([&] { return w.paints > painted; }, 5000));
}

}  // namespace
}  // namespace ballcloth::widgets
