#include "device/run/sweep_plot_input.h"

#include <gtest/gtest.h>

#include "tests/device/run/sweep_rows_support.h"

namespace ballcloth::device {
namespace {

TEST(SweepPlotInput, SeriesAreTheMeanAndRangeOfEachTargetsRepeats) {
  const std::vector<SweepRow> rows = {
      sweepRow(1, 1, false, 2.0, 0.9), sweepRow(1, 2, false, 4.0, 1.1),
      sweepRow(0.5, 1, false, 1.0, 0.5), sweepRow(1, 1, true, 3.0, 1.0)};
  const auto open = sweepSeries(rows, false, SweepFigure::kRadius);
  ASSERT_EQ(open.size(), 2U);
  EXPECT_DOUBLE_EQ(open[0].targetDegPerS, 0.5);
  EXPECT_DOUBLE_EQ(open[1].mean, 3.0);
  EXPECT_DOUBLE_EQ(open[1].min, 2.0);
  EXPECT_DOUBLE_EQ(open[1].max, 4.0);
  EXPECT_EQ(open[1].runs, 2);
  const auto spin = sweepSeries(rows, false, SweepFigure::kSpin);
  EXPECT_DOUBLE_EQ(spin[1].mean, 1.0);
  EXPECT_EQ(sweepSeries(rows, true, SweepFigure::kRadius).size(), 1U);
}

}  // namespace
}  // namespace ballcloth::device
