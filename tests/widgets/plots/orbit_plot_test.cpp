#include "widgets/plots/orbit_plot.h"

#include <gtest/gtest.h>

#include <QAction>
#include <QImage>
#include <QLocale>
#include <QTemporaryDir>
#include <cmath>

#include "tests/widgets/csv_read_support.h"
#include "tests/widgets/legend_pixels_support.h"

namespace ballcloth::widgets {
namespace {

// Reference: the clockwise 10 mm circle of docs/model.md section 6; measured (the fused estimate,
// the one shown by default): 0.8 of it, lagging; the gyro's 0.9 of that and the kinematic one
// 1.05 of it.
std::vector<PlotSample> circle(double t0, double durationS) {
  std::vector<PlotSample> out;
  for (int i = 0; i < std::lround(durationS * 200); ++i) {
    PlotSample s;
    s.tS = t0 + i * 0.005;
    const double w = 2 * M_PI * 0.5 * s.tS;
    s.XcrMm = {10 * std::cos(w), -10 * std::sin(w)};
    s.XcfMm = {8 * std::cos(w - 0.3), -8 * std::sin(w - 0.3)};
    s.XceMm = 0.9 * s.XcfMm;
    s.XckMm = 1.05 * s.XcfMm;
    out.push_back(s);
  }
  return out;
}

// Wide: legend beside the title; tall and narrow: on rows under it; short and wide: a column
// beside the square. In every case off the data, with each orbit's exact colour in its entry.
TEST(OrbitPlot, LegendIsBesideTheDataNeverOverIt) {
  OrbitPlot plot;
  plot.appendSamples(circle(0.0, 4.0));
  const std::vector<LegendEntry> entries = plot.legendEntries();
  ASSERT_EQ(entries.size(), 2u);
  for (const QSize size : {QSize(460, 360), QSize(230, 320), QSize(330, 150)}) {
    SCOPED_TRACE(size.width());
    plot.resize(size);
    const PlotLayout layout = plot.plotLayout();
    EXPECT_FALSE(layout.legend.intersects(layout.plot));
    EXPECT_TRUE(QRectF(plot.rect()).contains(layout.legend));
    EXPECT_NEAR(layout.plot.width(), layout.plot.height(), 1e-9);
    EXPECT_GT(layout.plot.width(), 60.0);
    const QImage img = plot.grab().toImage().convertToFormat(QImage::Format_RGB32);
    for (std::size_t i = 0; i < entries.size(); ++i) {
      EXPECT_GE(testing::pixelsOfColour(img, layout.legendEntries[i], entries[i].color), 20);
      EXPECT_EQ(testing::pixelsOfColour(img, layout.legendEntries[i], entries[1 - i].color), 0);
    }
  }
  plot.resize(330, 150);
  const PlotLayout beside = plot.plotLayout();
  EXPECT_GE(beside.legend.left(), beside.plot.right());
}

// With a feedback loop's command in the rows the plot shows a third curve, the commanded path
// (here 1.2 of the reference, leading it), with a legend entry of its own, still off the data; the
// curve is painted in the data area and only the command widens the range.
TEST(OrbitPlot, ShowsTheCommandedPathWhenTheRowsCarryOne) {
  OrbitPlot plot;
  plot.resize(460, 360);
  plot.appendSamples(circle(0.0, 4.0));
  EXPECT_EQ(plot.legendEntries().size(), 2u);
  EXPECT_EQ(plot.visibleCommandCount(), 0u);
  const double withoutCommand = plot.range().hi;
  plot.clear();
  std::vector<PlotSample> samples = circle(0.0, 4.0);
  for (PlotSample& s : samples) {
    const double w = 2 * M_PI * 0.5 * s.tS;
    s.XccMm = {12 * std::cos(w + 0.2), -12 * std::sin(w + 0.2)};
  }
  plot.appendSamples(samples);
  EXPECT_EQ(plot.visibleCommandCount(), plot.visibleCount());
  EXPECT_GT(plot.range().hi, withoutCommand);
  const std::vector<LegendEntry> entries = plot.legendEntries();
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[2].style, Qt::DashLine);
  for (const QSize size : {QSize(460, 360), QSize(230, 320), QSize(330, 150)}) {
    SCOPED_TRACE(size.width());
    plot.resize(size);
    const PlotLayout layout = plot.plotLayout();
    ASSERT_EQ(layout.legendEntries.size(), 3u);
    EXPECT_FALSE(layout.legend.intersects(layout.plot));
    EXPECT_TRUE(QRectF(plot.rect()).contains(layout.legend));
    const QImage img = plot.grab().toImage().convertToFormat(QImage::Format_RGB32);
    EXPECT_GE(testing::pixelsOfColour(img, layout.legendEntries[2], entries[2].color), 5);
    EXPECT_GE(testing::pixelsOfColour(img, layout.plot.toRect(), entries[2].color), 20);
  }
}

TEST(OrbitPlot, KeepsTheTailOfBothOrbits) {
  OrbitPlot plot;
  plot.setTailSeconds(3.0);
  plot.appendSamples(circle(0.0, 10.0));  // t = 0 .. 9.995
  // 6.995 .. 9.995: 601 samples, or 600 when rounding puts the one on the tail's start outside.
  const auto n = static_cast<double>(plot.visibleCount());
  EXPECT_NEAR(n, 601, 1);
  EXPECT_EQ(plot.visibleReferenceCount(), plot.visibleCount());
  EXPECT_EQ(plot.visibleMeasuredCount(), plot.visibleCount());
  const AxisRange r = plot.range();
  EXPECT_GT(r.hi, 10.0);
  EXPECT_LT(r.hi, 13.0);
  EXPECT_EQ(r.lo, -r.hi);
}

TEST(OrbitPlot, MissingMeasurementsAreCountedAsSuch) {
  OrbitPlot plot;
  auto s = circle(0.0, 1.0);
  for (std::size_t i = 0; i < s.size(); i += 2) s[i].XcfMm.setConstant(PlotSample::kNaN);
  plot.appendSamples(s);
  EXPECT_EQ(plot.visibleReferenceCount(), 200u);
  EXPECT_EQ(plot.visibleMeasuredCount(), 100u);
}

TEST(OrbitPlot, BothCurvesArePaintedAndTheTailFades) {
  OrbitPlot plot;
  plot.resize(400, 400);
  plot.appendSamples(circle(0.0, 10.0));
  const QImage img = plot.grab().toImage().convertToFormat(QImage::Format_RGB32);
  int green = 0, magenta = 0, faint = 0;
  for (int y = 0; y < img.height(); ++y) {
    for (int x = 0; x < img.width(); ++x) {
      const QRgb c = img.pixel(x, y);
      const bool g = qGreen(c) > qRed(c) + 40 && qGreen(c) > qBlue(c) + 40;
      const bool m = qRed(c) > qGreen(c) + 40 && qBlue(c) > qGreen(c) + 40;
      green += g ? 1 : 0;
      magenta += m ? 1 : 0;
      // Old segments are drawn with low alpha over the near-white background: pale tints.
      const bool paleGreen = qRed(c) > 200 && qGreen(c) > qRed(c) + 6 && qGreen(c) > qBlue(c) + 6;
      const bool paleMagenta =
          qGreen(c) > 200 && qRed(c) > qGreen(c) + 6 && qBlue(c) > qGreen(c) + 6;
      faint += paleGreen || paleMagenta ? 1 : 0;
    }
  }
  EXPECT_GT(green, 300);
  EXPECT_GT(magenta, 250);
  EXPECT_GT(faint, 20);
}

TEST(OrbitPlot, PauseFreezesAndZoomShrinksTheRange) {
  OrbitPlot plot;
  plot.appendSamples(circle(0.0, 4.0));
  plot.setPaused(true);
  plot.appendSamples(circle(4.0, 2.0));
  EXPECT_NEAR(static_cast<double>(plot.visibleCount()), 601, 1);  // the frozen tail 0.995 .. 3.995
  const double half = plot.range().hi;
  plot.setZoom(2.0);
  EXPECT_NEAR(plot.range().hi, half / 2, 1e-12);
  plot.setPaused(false);
  EXPECT_NEAR(static_cast<double>(plot.visibleCount()), 601, 1);  // 2.995 .. 5.995
}

TEST(OrbitPlot, ExportWritesTheVisibleTail) {
  OrbitPlot plot;
  plot.setTailSeconds(1.0);
  plot.appendSamples(circle(0.0, 5.0));
  QTemporaryDir dir;
  const QString path = dir.filePath("orbit.csv");
  ASSERT_EQ(plot.exportCsv(path), "");
  const auto t = testing::readCsv(path);
  EXPECT_EQ(t.header, (QStringList{"t_s", "Xcr_mm", "Ycr_mm", "Xcf_mm", "Ycf_mm"}));
  ASSERT_NEAR(static_cast<double>(t.rows.size()), 201, 1);
  for (const auto& r : t.rows) {
    const double w = 2 * M_PI * 0.5 * r[0];
    EXPECT_NEAR(r[1], 10 * std::cos(w), 1e-7);
    EXPECT_NEAR(r[2], -10 * std::sin(w), 1e-7);
    EXPECT_NEAR(std::hypot(r[3], r[4]), 8.0, 1e-7);
  }
  EXPECT_FALSE(plot.exportCsv(dir.filePath("missing/orbit.csv")).isEmpty());
}

// With the commanded path in view the export carries it too, under the session's names for it.
TEST(OrbitPlot, ExportHasTheCommandedPathWhileItIsShown) {
  OrbitPlot plot;
  plot.setTailSeconds(1.0);
  std::vector<PlotSample> samples = circle(0.0, 5.0);
  for (PlotSample& s : samples) {
    const double w = 2 * M_PI * 0.5 * s.tS;
    s.XccMm = {11 * std::cos(w + 0.1), -11 * std::sin(w + 0.1)};
  }
  plot.appendSamples(samples);
  QTemporaryDir dir;
  const QString path = dir.filePath("orbit.csv");
  ASSERT_EQ(plot.exportCsv(path), "");
  const auto t = testing::readCsv(path);
  EXPECT_EQ(t.header,
            (QStringList{"t_s", "Xcr_mm", "Ycr_mm", "Xcf_mm", "Ycf_mm", "Xcc_mm", "Ycc_mm"}));
  ASSERT_NEAR(static_cast<double>(t.rows.size()), 201, 1);
  for (const auto& r : t.rows) {
    const double w = 2 * M_PI * 0.5 * r[0];
    EXPECT_NEAR(r[5], 11 * std::cos(w + 0.1), 1e-7);
    EXPECT_NEAR(r[6], -11 * std::sin(w + 0.1), 1e-7);
  }
}

// The operator picks the estimate drawn as the measured orbit from the plot's context menu: the
// curve, its legend entry, the range and the export follow it, and the menu shows the choice.
TEST(OrbitPlot, TheContextMenuChoosesTheEstimateShown) {
  OrbitPlot plot;
  plot.resize(460, 360);
  plot.setTailSeconds(2.0);
  plot.appendSamples(circle(0.0, 4.0));
  EXPECT_EQ(plot.estimate(), device::ContactEstimate::kFused);
  EXPECT_EQ(plot.legendEntries()[1].name,
            OrbitPlot::estimateLegendText(device::ContactEstimate::kFused));
  QAction* gyro = plot.findChild<QAction*>(QStringLiteral("estimate_gyro"));
  QAction* kinematic = plot.findChild<QAction*>(QStringLiteral("estimate_kinematic"));
  QAction* fused = plot.findChild<QAction*>(QStringLiteral("estimate_fused"));
  ASSERT_TRUE(gyro && kinematic && fused);
  EXPECT_TRUE(fused->isChecked());
  std::vector<device::ContactEstimate> seen;
  QObject::connect(&plot, &OrbitPlot::estimateChanged,
                   [&](device::ContactEstimate e) { seen.push_back(e); });

  // The measured curve is painted where the chosen estimate's circle runs: on a ray from the
  // centre, the magenta pixels sit at 0.8 (fused), 0.72 (gyro) and 0.84 (kinematic) of the radius.
  const auto measuredRadiusPx = [&] {
    const QImage img = plot.grab().toImage().convertToFormat(QImage::Format_RGB32);
    const QRectF area = plot.plotLayout().plot;
    const QPointF centre = area.center();
    // The newest point of every estimate is at phase w = pi * 4 - 0.3 (a dot drawn there), so
    // read the ray a quarter turn behind it, where only the tail runs.
    const double phase = 2 * M_PI * 0.5 * 3.5 - 0.3;
    const QPointF dir(std::cos(phase), std::sin(phase));  // y down on screen = -y in mm
    double found = -1.0;
    for (double r = 0.0; r < area.width() / 2; r += 0.25) {
      const QPoint p = (centre + r * dir).toPoint();
      const QRgb c = img.pixel(p);
      if (qRed(c) > qGreen(c) + 40 && qBlue(c) > qGreen(c) + 40) found = r;
    }
    return found;
  };
  const double fusedPx = measuredRadiusPx();
  gyro->trigger();
  EXPECT_EQ(plot.estimate(), device::ContactEstimate::kGyro);
  EXPECT_TRUE(gyro->isChecked());
  EXPECT_FALSE(fused->isChecked());
  EXPECT_EQ(plot.legendEntries()[1].name,
            OrbitPlot::estimateLegendText(device::ContactEstimate::kGyro));
  const double gyroPx = measuredRadiusPx();
  plot.setEstimate(device::ContactEstimate::kKinematic);
  EXPECT_TRUE(kinematic->isChecked());
  const double kinematicPx = measuredRadiusPx();
  ASSERT_GT(fusedPx, 0.0);
  EXPECT_NEAR(gyroPx / fusedPx, 0.9, 0.03);
  EXPECT_NEAR(kinematicPx / fusedPx, 1.05, 0.03);
  EXPECT_EQ(seen, (std::vector<device::ContactEstimate>{device::ContactEstimate::kGyro,
                                                        device::ContactEstimate::kKinematic}));
  QTemporaryDir dir;
  ASSERT_EQ(plot.exportCsv(dir.filePath("orbit.csv")), "");
  const auto t = testing::readCsv(dir.filePath("orbit.csv"));
  EXPECT_EQ(t.header, (QStringList{"t_s", "Xcr_mm", "Ycr_mm", "Xck_mm", "Yck_mm"}));
  ASSERT_FALSE(t.rows.empty());
  EXPECT_NEAR(std::hypot(t.rows[0][3], t.rows[0][4]), 8.4, 1e-7);
}

// The title carries the slip indicator of the newest sample that has one.
TEST(OrbitPlot, TheTitleCarriesTheSlipIndicator) {
  OrbitPlot plot;
  std::vector<PlotSample> samples = circle(0.0, 2.0);
  const QString plain = plot.shownTitle();
  plot.appendSamples(samples);
  EXPECT_EQ(plot.shownTitle(), plain);
  samples = circle(2.0, 1.0);
  samples[10].slipIndicator = 0.9012;
  plot.appendSamples(samples);
  EXPECT_NE(plot.shownTitle(), plain);
  EXPECT_TRUE(plot.shownTitle().contains(QLocale().toString(0.90, 'f', 2)))
      << plot.shownTitle().toStdString();
}

}  // namespace
}  // namespace ballcloth::widgets
