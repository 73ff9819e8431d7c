#include "widgets/plots/time_plot.h"

#include <gtest/gtest.h>

#include <QImage>
#include <QTemporaryDir>
#include <cmath>
#include <limits>

#include "tests/widgets/csv_read_support.h"
#include "tests/widgets/legend_pixels_support.h"

namespace ballcloth::widgets {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const QColor kRed(220, 0, 0);
const QColor kBlue(0, 0, 220);

// Feeds 200 Hz rows (t, sin t, cos t) from t0 for durationS, in batches of 10 like the GUI's timer.
void feed(TimePlot& plot, double t0, double durationS) {
  const int n = static_cast<int>(std::lround(durationS * 200));
  for (int start = 0; start < n; start += 10) {
    std::vector<double> t, v;
    for (int i = start; i < std::min(n, start + 10); ++i) {
      const double ti = t0 + i * 0.005;
      t.push_back(ti);
      v.insert(v.end(), {std::sin(ti), std::cos(ti)});
    }
    plot.appendSamples(t, v);
  }
}

class TimePlotTest : public ::testing::Test {
 protected:
  TimePlot plot_{"Xc", "Xc (mm)", {{"reference", kRed}, {"measured", kBlue}}};
};

TEST_F(TimePlotTest, ShowsTheLastWindowOfBothChannels) {
  feed(plot_, 0.0, 15.0);  // t = 0 .. 14.995
  EXPECT_EQ(plot_.sampleCount(), 3000u);
  const AxisRange tr = plot_.visibleTimeRange();
  EXPECT_NEAR(tr.hi, 14.995, 1e-9);
  EXPECT_NEAR(tr.lo, 4.995, 1e-9);
  // 10 s at 200 Hz: 2001 samples, or 2000 when rounding puts the one on the window's start outside.
  EXPECT_NEAR(static_cast<double>(plot_.visiblePointCount(0)), 2001, 1);
  EXPECT_NEAR(static_cast<double>(plot_.visiblePointCount(1)), 2001, 1);
  const AxisRange yr = plot_.visibleValueRange();
  EXPECT_LT(yr.lo, -0.99);
  EXPECT_GT(yr.hi, 0.99);
}

TEST_F(TimePlotTest, BothCurvesArePainted) {
  plot_.resize(600, 220);
  feed(plot_, 0.0, 12.0);
  const QImage img = plot_.grab().toImage().convertToFormat(QImage::Format_RGB32);
  int red = 0, blue = 0;
  for (int y = 0; y < img.height(); ++y) {
    for (int x = 0; x < img.width(); ++x) {
      const QRgb c = img.pixel(x, y);
      red += (qRed(c) > 180 && qGreen(c) < 90 && qBlue(c) < 90) ? 1 : 0;
      blue += (qBlue(c) > 180 && qGreen(c) < 90 && qRed(c) < 90) ? 1 : 0;
    }
  }
  // A sine over ~10 s on a ~500 px wide plot is a line of at least ~500 pixels, minus the legend.
  EXPECT_GT(red, 400);
  EXPECT_GT(blue, 400);
}

// The tallest run of blue pixels in one column of a plot of v (200 Hz) on one yaw channel, and the
// height of the data area: a line that jumps draws a tall column, a break draws none.
std::pair<int, int> tallestColumn(const std::vector<double>& v, double wrapPeriod) {
  TimePlot plot("yaw", "deg", {{"yaw", kBlue, Qt::SolidLine, wrapPeriod}});
  plot.resize(600, 300);
  std::vector<double> t;
  for (std::size_t i = 0; i < v.size(); ++i) t.push_back(static_cast<double>(i) * 0.005);
  plot.appendSamples(t, v);
  const QImage img = plot.grab().toImage().convertToFormat(QImage::Format_RGB32);
  const QRect area = plot.plotLayout().plot.toAlignedRect();
  int tallest = 0;
  for (int x = area.left() + 2; x < area.right() - 2; ++x) {
    int n = 0;
    for (int y = area.top(); y <= area.bottom(); ++y) {
      const QRgb c = img.pixel(x, y);
      n += (qBlue(c) > 150 && qRed(c) < 120 && qGreen(c) < 120) ? 1 : 0;
    }
    tallest = std::max(tallest, n);
  }
  return {tallest, area.height()};
}

// A yaw angle rising through +180 deg reappears at -180 deg: with the channel's wrap period the
// plot breaks the line there; without it a line crosses the whole plot at every wrap.
TEST(TimePlotWrap, AWrappingAngleBreaksTheLineInsteadOfCrossingThePlot) {
  std::vector<double> v;
  for (int i = 0; i < 2000; ++i) {  // 10 s at 200 Hz, 100 deg/s: five wraps
    v.push_back(std::remainder(100.0 * i * 0.005, 360.0));
  }
  const auto [wrapped, h1] = tallestColumn(v, 360.0);
  const auto [crossing, h2] = tallestColumn(v, 0.0);
  EXPECT_GT(crossing, 0.8 * h2) << "without a wrap period the wrap is drawn as a vertical line";
  EXPECT_LT(wrapped, 0.2 * h1);
}

// A step of less than half a turn is no wrap: the line follows it, however steep (the plot once
// broke at a quarter turn to hide the 180 deg flips of badly chosen Euler angles).
TEST(TimePlotWrap, AStepShorterThanHalfATurnIsDrawn) {
  std::vector<double> v(2000, -60.0);
  for (std::size_t i = 1000; i < v.size(); ++i) v[i] = 100.0;  // 160 deg between two samples
  const auto [tallest, height] = tallestColumn(v, 360.0);
  EXPECT_GT(tallest, 0.8 * height) << "the step is drawn as the data says";
}

// The legend sits in the header strip, beside the title when there is room and on a row of its
// own when not, but never over the data; each channel's exact colour is in it and nowhere else in
// the header (the data is all inside the plot area).
TEST_F(TimePlotTest, LegendIsBesideTheDataNeverOverIt) {
  feed(plot_, 0.0, 12.0);
  for (const QSize size : {QSize(600, 220), QSize(200, 150)}) {
    plot_.resize(size);
    const PlotLayout layout = plot_.plotLayout();
    SCOPED_TRACE(size.width());
    ASSERT_FALSE(layout.legend.isEmpty());
    EXPECT_FALSE(layout.legend.intersects(layout.plot));
    EXPECT_LE(layout.legend.bottom(), layout.plot.top());
    EXPECT_TRUE(QRectF(plot_.rect()).contains(layout.legend));
    EXPECT_GT(layout.plot.height(), 30.0);
    const QImage img = plot_.grab().toImage().convertToFormat(QImage::Format_RGB32);
    ASSERT_EQ(layout.legendEntries.size(), 2u);
    for (int c = 0; c < 2; ++c) {
      const QRectF& entry = layout.legendEntries[c];
      EXPECT_GE(testing::pixelsOfColour(img, entry, plot_.channel(c).color), 20) << "channel " << c;
      // The swatch of one channel does not carry the other's colour.
      EXPECT_EQ(testing::pixelsOfColour(img, entry, plot_.channel(1 - c).color), 0);
    }
  }
  // Wide: one header row; narrow: the legend moves under the title and the data area shrinks.
  plot_.resize(600, 220);
  const PlotLayout wide = plot_.plotLayout();
  EXPECT_LT(wide.legend.top(), wide.titleBaseline.y());
  plot_.resize(200, 150);
  const PlotLayout narrow = plot_.plotLayout();
  EXPECT_GT(narrow.legend.top(), narrow.titleBaseline.y());
}

TEST_F(TimePlotTest, UpperPlotsOfAStackLeaveTheTimeLabelsToTheBottomOne) {
  plot_.resize(400, 160);
  const double withLabels = plot_.plotLayout().plot.height();
  plot_.setTimeAxisLabelsShown(false);
  EXPECT_GT(plot_.plotLayout().plot.height(), withLabels + 20);
  EXPECT_LT(plot_.minimumSizeHint().height(), 100);
}

TEST_F(TimePlotTest, NaNIsAGapAndOlderRowsAreDropped) {
  plot_.appendSamples(std::vector<double>{0.0, 0.005, 0.01},
                      std::vector<double>{1, kNaN, 2, kNaN, 3, 4});
  EXPECT_EQ(plot_.visiblePointCount(0), 3u);
  EXPECT_EQ(plot_.visiblePointCount(1), 1u);
  plot_.appendSamples(std::vector<double>{0.002}, std::vector<double>{9, 9});  // older: dropped
  EXPECT_EQ(plot_.sampleCount(), 3u);
  plot_.appendSamples(std::vector<double>{1.0}, std::vector<double>{9});  // wrong width: ignored
  EXPECT_EQ(plot_.sampleCount(), 3u);
}

TEST_F(TimePlotTest, PauseFreezesTheViewWhileDataKeepArriving) {
  feed(plot_, 0.0, 12.0);
  plot_.setPaused(true);
  const AxisRange frozen = plot_.visibleTimeRange();
  feed(plot_, 12.0, 3.0);
  EXPECT_EQ(plot_.sampleCount(), 3000u);
  EXPECT_EQ(plot_.visibleTimeRange().hi, frozen.hi);
  plot_.setViewEnd(8.0);  // pan back while paused
  EXPECT_NEAR(plot_.visibleTimeRange().hi, 8.0, 1e-12);
  plot_.setPaused(false);
  EXPECT_NEAR(plot_.visibleTimeRange().hi, 14.995, 1e-9);
}

TEST_F(TimePlotTest, ZoomNarrowsTheWindowWithinLimits) {
  feed(plot_, 0.0, 12.0);
  plot_.setWindowSeconds(2.0);
  EXPECT_NEAR(static_cast<double>(plot_.visiblePointCount(0)), 401, 1);
  plot_.setWindowSeconds(0.01);
  EXPECT_EQ(plot_.windowSeconds(), 0.5);
}

TEST_F(TimePlotTest, HistoryIsBounded) {
  plot_.setHistorySeconds(5.0);
  feed(plot_, 0.0, 12.0);
  EXPECT_LE(plot_.sampleCount(), 1001u);
}

TEST_F(TimePlotTest, ExportWritesExactlyTheVisibleRows) {
  feed(plot_, 0.0, 15.0);
  plot_.setWindowSeconds(1.0);
  QTemporaryDir dir;
  const QString path = dir.filePath("xc.csv");
  ASSERT_EQ(plot_.exportCsv(path), "");
  const auto t = testing::readCsv(path);
  EXPECT_EQ(t.header, (QStringList{"t_s", "reference", "measured"}));
  ASSERT_NEAR(static_cast<double>(t.rows.size()), 201, 1);
  for (const auto& r : t.rows) {
    ASSERT_EQ(r.size(), 3u);
    EXPECT_GE(r[0], 13.995 - 1e-6);
    EXPECT_NEAR(r[1], std::sin(r[0]), 1e-8);
    EXPECT_NEAR(r[2], std::cos(r[0]), 1e-8);
  }
  EXPECT_NEAR(t.rows.back()[0], 14.995, 1e-9);
}

}  // namespace
}  // namespace ballcloth::widgets
