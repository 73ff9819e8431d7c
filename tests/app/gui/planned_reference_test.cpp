#include "app/gui/planned_reference.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ballcloth::gui {
namespace {

TEST(PlannedReference, ACircleIsOneClosedClockwiseTurnAtItsRadius) {
  model::Orbit circle;  // clockwise, C = 10 mm, f = 0.5 Hz
  const auto pts = plannedReference(circle, 240);
  ASSERT_EQ(pts.size(), 241u);
  EXPECT_LT((pts.front() - pts.back()).norm(), 1e-9);  // closed
  for (const auto& p : pts) EXPECT_NEAR(p.norm(), 10.0, 1e-9);
  // Clockwise seen from above: the signed area (shoelace) is negative, -pi C^2.
  double area = 0.0;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    area += 0.5 * (pts[i].x() * pts[i + 1].y() - pts[i + 1].x() * pts[i].y());
  }
  EXPECT_NEAR(area, -M_PI * 100.0, M_PI * 100.0 * 1e-3);  // a 240-gon's area
}

TEST(PlannedReference, ALissajousSpansItsWholePeriod) {
  model::Orbit o;
  o.type = model::OrbitType::kLissajous;
  o.param = 1.5;  // 3/2: repeats after 2/f
  o.fHz = 0.5;
  const auto pts = plannedReference(o, 400);
  ASSERT_EQ(pts.size(), 401u);
  EXPECT_LT((pts.front() - pts.back()).norm(), 1e-9);
  // Its middle is t = 2 s, which a single 1/f span would end at.
  EXPECT_LT((pts[200] - o.at(2.0)).norm(), 1e-12);
}

TEST(PlannedReference, AnOpenLissajousShowsTenCyclesAndBadInputGivesNothing) {
  model::Orbit o;
  o.type = model::OrbitType::kLissajous;
  o.param = M_PI;  // no fraction p/q with q <= 1000 close enough: never repeats
  o.fHz = 0.5;
  ASSERT_FALSE(std::isfinite(o.periodS()));
  const auto pts = plannedReference(o, 100);
  ASSERT_EQ(pts.size(), 101u);
  EXPECT_LT((pts.back() - o.at(20.0)).norm(), 1e-12);  // 10 cycles of 0.5 Hz
  EXPECT_TRUE(plannedReference(o, 0).empty());
  o.fHz = 0.0;
  EXPECT_TRUE(plannedReference(o, 100).empty());
}

}  // namespace
}  // namespace ballcloth::gui
