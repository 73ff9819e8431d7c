#include "widgets/plots/time_plots.h"

#include <gtest/gtest.h>

#include <QTemporaryDir>
#include <cmath>

#include "tests/widgets/csv_read_support.h"
#include "widgets/plots/time_plot.h"

namespace ballcloth::widgets {
namespace {

std::vector<PlotSample> samples(double t0, int n) {
  std::vector<PlotSample> out;
  for (int i = 0; i < n; ++i) {
    PlotSample s;
    s.tS = t0 + i * 0.005;
    s.XcrMm = {std::cos(s.tS), -std::sin(s.tS)};
    s.XceMm = 0.9 * s.XcrMm;
    s.spinTargetDegPerS = 30;
    s.spinDegPerS = 20 + s.tS;
    s.eulerDeg = {1, 2, 3 * s.tS};
    out.push_back(s);
  }
  return out;
}

TEST(TimePlots, RoutesEachQuantityToItsPlot) {
  TimePlots plots;
  plots.appendSamples(samples(0.0, 400));
  for (TimePlot* p : {plots.xcPlot(), plots.ycPlot(), plots.spinPlot(), plots.eulerPlot()}) {
    EXPECT_EQ(p->sampleCount(), 400u);
    for (int c = 0; c < p->channelCount(); ++c) EXPECT_EQ(p->visiblePointCount(c), 400u);
  }
  const auto xc = plots.xcPlot()->visibleRows();
  EXPECT_NEAR(xc.back()[1], std::cos(1.995), 1e-12);
  EXPECT_NEAR(xc.back()[2], 0.9 * std::cos(1.995), 1e-12);
  const auto spin = plots.spinPlot()->visibleRows();
  EXPECT_EQ(spin.back()[1], 30);  // target first
  EXPECT_NEAR(spin.back()[2], 21.995, 1e-12);
}

TEST(TimePlots, PauseAndZoomApplyToEveryPlot) {
  TimePlots plots;
  plots.appendSamples(samples(0.0, 3000));
  plots.ycPlot()->setWindowSeconds(2.0);  // zoom one plot with the wheel...
  plots.spinPlot()->setPaused(true);      // ...pause another
  for (TimePlot* p : {plots.xcPlot(), plots.ycPlot(), plots.spinPlot(), plots.eulerPlot()}) {
    EXPECT_EQ(p->windowSeconds(), 2.0);
    EXPECT_TRUE(p->isPaused());
  }
  EXPECT_TRUE(plots.isPaused());
}

TEST(TimePlots, ExportJoinsAllPlotsOnTheVisibleTimes) {
  TimePlots plots;
  plots.appendSamples(samples(0.0, 3000));
  plots.setWindowSeconds(1.0);
  QTemporaryDir dir;
  const QString path = dir.filePath("plots.csv");
  ASSERT_EQ(plots.exportCsv(path), "");
  const auto t = testing::readCsv(path);
  ASSERT_EQ(t.header.size(), 10);  // t, 2 + 2 + 2 + 3 channels
  EXPECT_EQ(t.header[0], "t_s");
  ASSERT_NEAR(static_cast<double>(t.rows.size()), 201, 1);
  for (const auto& r : t.rows) {
    ASSERT_EQ(r.size(), 10u);
    EXPECT_NEAR(r[1], std::cos(r[0]), 1e-8);   // Xc reference
    EXPECT_NEAR(r[4], -0.9 * std::sin(r[0]), 1e-8);  // Yc measured
    EXPECT_NEAR(r[6], 20 + r[0], 1e-7);        // spin measured
    EXPECT_NEAR(r[9], 3 * r[0], 1e-7);         // yaw
  }
}

}  // namespace
}  // namespace ballcloth::widgets
