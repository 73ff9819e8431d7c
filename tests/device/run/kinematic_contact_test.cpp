#include "device/run/kinematic_contact.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "model/equilibrium_solver.h"

namespace ballcloth::device {
namespace {

// The warm-started contact point along a path of heights is the model's own equilibrium there:
// a cold solve of each heights on its own (the independent method) lands on the same point.
TEST(KinematicContact, IsTheEquilibriumAtTheMeasuredHeights) {
  const model::Params p;
  const model::EquilibriumSolver cold(p);
  KinematicContact k(p);
  EXPECT_TRUE(k.start({0, 0}, {9, 9}));
  for (int i = 0; i <= 100; ++i) {
    const double t = i * 0.02;
    const Eigen::Vector2d z(12.0 * std::cos(3.1 * t), -9.0 * std::sin(3.1 * t + 0.4));
    ASSERT_TRUE(k.add(z)) << t;
    EXPECT_TRUE(k.measured());
    const model::Equilibrium eq = cold.solve(z);
    ASSERT_TRUE(eq.ok()) << eq.reason;
    EXPECT_LT((k.contact() - eq.Xc).norm(), 1e-7) << t;
  }
  EXPECT_EQ(k.misses(), 0);
}

// Heights where no taut cloth holds the ball: the estimate holds where it was, says the sample was
// not measured and counts it; the next reachable heights measure again. Before any equilibrium it
// is the start point given.
TEST(KinematicContact, HoldsWithoutAnEquilibrium) {
  const model::Params p;
  KinematicContact k(p);
  EXPECT_FALSE(k.start({60, 0}, {1.5, -2.0}));  // strand 1 would be slack
  EXPECT_EQ(k.contact(), Eigen::Vector2d(1.5, -2.0));
  EXPECT_EQ(k.misses(), 1);
  ASSERT_TRUE(k.add({5, -3}));
  const Eigen::Vector2d there = k.contact();
  EXPECT_FALSE(k.add({200, 0}));
  EXPECT_FALSE(k.measured());
  EXPECT_EQ(k.contact(), there);
  EXPECT_FALSE(k.add({std::nan(""), 0}));
  EXPECT_EQ(k.contact(), there);
  EXPECT_EQ(k.misses(), 3);
  EXPECT_TRUE(k.add({5, -3}));
  EXPECT_LT((k.contact() - there).norm(), 1e-9);
}

// The same heights in the same order give the same points to the bit (a replay's estimate is the
// live run's).
TEST(KinematicContact, IsDeterministic) {
  const model::Params p;
  KinematicContact a(p);
  KinematicContact b(p);
  a.start({1, 2}, {0, 0});
  b.start({1, 2}, {0, 0});
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector2d z(10.0 * std::sin(0.2 * i), 7.0 * std::cos(0.13 * i));
    a.add(z);
    b.add(z);
    EXPECT_EQ(std::memcmp(a.contact().data(), b.contact().data(), sizeof(double) * 2), 0) << i;
  }
}

TEST(KinematicContact, RefusesInvalidParams) {
  model::Params p;
  p.R = -1.0;
  EXPECT_THROW(KinematicContact{p}, std::invalid_argument);
}

}  // namespace
}  // namespace ballcloth::device
