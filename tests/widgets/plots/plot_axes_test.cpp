#include "widgets/plots/plot_axes.h"

#include <gtest/gtest.h>

#include <QFont>
#include <cmath>

namespace ballcloth::widgets {
namespace {

TEST(NiceTicks, KnownRanges) {
  EXPECT_EQ(niceTicks(0, 7.3, 6), (std::vector<double>{0, 2, 4, 6}));
  EXPECT_EQ(niceTicks(-10, 10, 5), (std::vector<double>{-10, -5, 0, 5, 10}));
  EXPECT_EQ(niceTicks(5, 15, 3), (std::vector<double>{5, 10, 15}));
}

// Against the definition, by brute force over many ranges: count the multiples of every 1-2-5 step
// in the range directly, and check the ticks are those of the finest step with at most maxTicks of
// them, or of the coarsest with two when that finest one leaves fewer than two.
int multiplesIn(double lo, double hi, double step) {
  if ((hi - lo) / step > 1000) return 1000;  // far more than any maxTicks here: no need to count
  int n = 0;
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * step; k += 1) ++n;
  return n;
}

TEST(NiceTicks, MatchTheDefinitionByBruteForce) {
  std::vector<double> steps;
  for (int e = -6; e <= 7; ++e) {
    for (double m : {1.0, 2.0, 5.0}) steps.push_back(m * std::pow(10.0, e));
  }
  for (double lo : {-1234.5, -3.0, 0.0, 0.001, 17.0}) {
    for (double span : {1e-3, 0.37, 1.0, 9.99, 250.0, 1e5}) {
      for (int maxTicks : {2, 4, 7, 12}) {
        const double hi = lo + span;
        double expected = 0;
        for (double s : steps) {
          if (multiplesIn(lo, hi, s) <= maxTicks) {
            expected = s;
            break;
          }
        }
        if (multiplesIn(lo, hi, expected) < 2) {
          for (auto it = steps.rbegin(); it != steps.rend(); ++it) {
            if (multiplesIn(lo, hi, *it) >= 2) {
              expected = *it;
              break;
            }
          }
        }
        const auto t = niceTicks(lo, hi, maxTicks);
        SCOPED_TRACE(::testing::Message() << lo << " + " << span << ", " << maxTicks);
        ASSERT_EQ(static_cast<int>(t.size()), multiplesIn(lo, hi, expected));
        ASSERT_GE(t.size(), 2u);
        for (std::size_t i = 0; i < t.size(); ++i) {
          EXPECT_GE(t[i], lo - 1e-9 * span);
          EXPECT_LE(t[i], hi + 1e-9 * span);
          EXPECT_NEAR(t[i] / expected, std::round(t[i] / expected), 1e-6);
          if (i > 0) {
            EXPECT_NEAR(t[i] - t[i - 1], expected, 1e-6 * expected);
          }
        }
      }
    }
  }
}

TEST(NiceTicks, DegenerateInputGivesNoTicks) {
  EXPECT_TRUE(niceTicks(1, 1, 5).empty());
  EXPECT_TRUE(niceTicks(2, 1, 5).empty());
  EXPECT_TRUE(niceTicks(0, NAN, 5).empty());
  EXPECT_TRUE(niceTicks(0, 1, 1).empty());
}

TEST(PaddedRange, ContainsTheDataAndHasAtLeastTheMinimumSpan) {
  const AxisRange r = paddedRange(-2, 8, 1);
  EXPECT_LT(r.lo, -2);
  EXPECT_GT(r.hi, 8);
  EXPECT_NEAR((r.lo + r.hi) / 2, 3, 1e-12);
  const AxisRange flat = paddedRange(5, 5, 2);
  EXPECT_NEAR(flat.lo, 4, 1e-12);
  EXPECT_NEAR(flat.hi, 6, 1e-12);
  const AxisRange empty = paddedRange(INFINITY, -INFINITY, 2);
  EXPECT_NEAR(empty.span(), 2, 1e-12);
}

// Over a sweep of widget sizes, with and without a square data area: the legend entries never
// touch the data area, the title or each other, and stay inside the widget when it is wide enough
// for the widest entry.
TEST(PlotLayout, LegendNeverOverlapsDataTitleOrItself) {
  const QFont font;
  const QFontMetricsF fm(font);
  const QString title = QStringLiteral("Ball orientation");
  const std::vector<LegendEntry> legend = {
      {QStringLiteral("roll"), Qt::red},
      {QStringLiteral("pitch"), Qt::green},
      {QStringLiteral("a much longer name"), Qt::blue, Qt::DashLine}};
  QFont bold = font;
  bold.setBold(true);
  const double titleWidth = QFontMetricsF(bold).horizontalAdvance(title);
  int cases = 0;
  for (int w = 160; w <= 820; w += 37) {
    for (int h = 110; h <= 520; h += 41) {
      for (bool square : {false, true}) {
        const QRectF widget(0, 0, w, h);
        const PlotLayout l = layoutPlot(widget, font, title, legend, {.square = square});
        SCOPED_TRACE(QStringLiteral("%1x%2 square %3").arg(w).arg(h).arg(square).toStdString());
        ASSERT_EQ(l.legendEntries.size(), legend.size());
        const QRectF titleBox(l.titleBaseline.x(), l.titleBaseline.y() - fm.ascent(), titleWidth,
                              fm.height());
        for (std::size_t i = 0; i < legend.size(); ++i) {
          const QRectF& e = l.legendEntries[i];
          EXPECT_FALSE(e.intersects(l.plot));
          EXPECT_FALSE(e.intersects(titleBox));
          for (std::size_t j = i + 1; j < legend.size(); ++j) {
            EXPECT_FALSE(e.intersects(l.legendEntries[j]));
          }
          if (w >= 300) {
            EXPECT_TRUE(widget.contains(e));
          }
        }
        if (square) {
          EXPECT_NEAR(l.plot.width(), l.plot.height(), 1e-9);
        }
        EXPECT_TRUE(widget.contains(l.plot));
        ++cases;
      }
    }
  }
  EXPECT_GT(cases, 300);
}

}  // namespace
}  // namespace ballcloth::widgets
