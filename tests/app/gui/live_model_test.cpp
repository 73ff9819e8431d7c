#include "app/gui/live_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ballcloth::gui {
namespace {

device::SessionRow imuRow(double tS, const Eigen::Vector3d& gyroDps) {
  device::SessionRow r;
  r.sample.tS = tS;
  r.sample.hasImu = true;
  r.sample.gyroDps = gyroDps;
  r.sample.accG = {0, 0, 1};
  return r;
}

// Rolling about the base y axis at a constant rate moves the contact point along +x at R w
// (docs/model.md section 5): the closed form the live model's dead reckoning must reproduce.
TEST(LiveModel, DeadReckonsTheContactPointOfAConstantRoll) {
  model::Params p;
  LiveModel live(p);
  const double wDps = 10.0, dt = 0.005;
  std::vector<device::SessionRow> rows;
  for (int i = 0; i <= 200; ++i) rows.push_back(imuRow(i * dt, {0, wDps, 0}));
  const auto out = live.add(rows, false);
  ASSERT_EQ(out.size(), rows.size());
  const double expectedX = p.R * (wDps * std::numbers::pi / 180.0) * 200 * dt;
  EXPECT_NEAR(out.back().XceMm.x(), expectedX, 1e-6 * expectedX);
  EXPECT_NEAR(out.back().XceMm.y(), 0.0, 1e-9);
  EXPECT_TRUE(std::isnan(out.back().XcrMm.x()));  // no reference outside a run
  EXPECT_NEAR(out.back().spinDegPerS, 0.0, 1e-9);
}

// Spin is the rate of the ball's twist about the vertical over the window: with the ball upright and
// a constant gyro z it is that gyro rate, past a full turn as well (the twist is unwrapped).
TEST(LiveModel, SpinAboutTheVerticalIsTheGyroZWhileUpright) {
  LiveModel live;
  live.setSpinTarget(30.0);
  std::vector<device::SessionRow> rows;
  for (int i = 0; i <= 100; ++i) rows.push_back(imuRow(i * 0.02, {0, 0, 30.0}));
  const auto out = live.add(rows, false);
  EXPECT_NEAR(out.back().spinDegPerS, 30.0, 1e-6);
  LiveModel fast;
  std::vector<device::SessionRow> turns;
  for (int i = 0; i <= 500; ++i) turns.push_back(imuRow(i * 0.01, {0, 0, 400.0}));
  EXPECT_NEAR(fast.add(turns, false).back().spinDegPerS, 400.0, 1e-6);
  EXPECT_TRUE(std::isnan(out[10].spinDegPerS));  // 0.2 s: less than half the 1 s window yet
  EXPECT_DOUBLE_EQ(out.back().spinTargetDegPerS, 30.0);
  // Yaw after 2 s at 30 deg/s: 60 deg, the other angles untouched.
  EXPECT_NEAR(out.back().eulerDeg[2], 60.0, 1e-6);
  EXPECT_NEAR(out.back().eulerDeg[0], 0.0, 1e-6);
}

TEST(LiveModel, RunRowsKeepTheirOwnReferenceAndEstimateAndFeedTheTails) {
  LiveModel live;
  live.setTailSeconds(1.0);
  std::vector<device::SessionRow> rows;
  for (int i = 0; i < 300; ++i) {
    device::SessionRow r = imuRow(i * 0.01, {0, 0, 0});
    r.XcrMm = {std::cos(i * 0.01), std::sin(i * 0.01)};
    r.XceMm = {0.5, -0.5};
    rows.push_back(r);
  }
  const auto out = live.add(rows, true);
  EXPECT_EQ(out[10].XcrMm, rows[10].XcrMm);
  EXPECT_EQ(out[10].XceMm, rows[10].XceMm);
  // One second of tail at 100 Hz: 101 points (both ends inside).
  EXPECT_NEAR(static_cast<double>(live.referenceTail().size()), 101.0, 1.0);
  EXPECT_EQ(live.referenceTail().back(), rows.back().XcrMm);
}

TEST(LiveModel, EquilibriumFollowsTheMeasuredHeights) {
  model::Params p;
  LiveModel live(p);
  device::SessionRow r = imuRow(0.0, {0, 0, 0});
  r.sample.zMm = {8.0, -4.0};
  live.add(std::vector<device::SessionRow>{r}, false);
  const model::Equilibrium cold = model::EquilibriumSolver(p).solve(r.sample.zMm);
  ASSERT_TRUE(cold.ok());
  ASSERT_TRUE(live.equilibrium().ok());
  EXPECT_NEAR((live.equilibrium().Xc - cold.Xc).norm(), 0.0, 1e-6);
}

}  // namespace
}  // namespace ballcloth::gui
