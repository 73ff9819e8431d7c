#include "model/params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ballcloth::model {
namespace {

void expectRefused(const Params& p, const std::string& fragment) {
  const auto e = validate(p);
  ASSERT_TRUE(e.has_value()) << "expected: " << fragment;
  EXPECT_NE(e->find(fragment), std::string::npos) << *e;
}

TEST(ValidateParams, AcceptsTheBenchAndItsRange) {
  EXPECT_FALSE(validate(Params{}).has_value());
  for (double a : {35.0, 105.0}) {
    for (double R : {10.0, 30.0}) {
      Params p;
      p.a = a;
      p.R = R;
      EXPECT_FALSE(validate(p).has_value()) << a << " " << R;
    }
  }
}

TEST(ValidateParams, NamesTheBadValue) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Params p;
  p.R = 0;
  expectRefused(p, "R (ball radius) must be > 0 mm (got 0)");
  p = {};
  p.a = -5;
  expectRefused(p, "a (fingertip triangle side) must be > 0 mm (got -5)");
  p = {};
  p.A = 0;
  expectRefused(p, "A (cloth triangle side) must be > 0 mm (got 0)");
  p = {};
  p.A = nan;
  expectRefused(p, "A (cloth triangle side) must be a finite number of mm (got nan)");
  p = {};
  p.R = INFINITY;
  expectRefused(p, "R (ball radius) must be a finite number of mm (got inf)");
  p = {};
  p.massKg = 0;
  expectRefused(p, "M (ball mass) must be > 0 kg (got 0)");
  p = {};
  p.gMPerS2 = -9.81;
  expectRefused(p, "g (gravity) must be > 0 m/s^2 (got -9.81)");
  p = {};
  p.z3 = nan;
  expectRefused(p, "z3 (fixed fingertip height) must be a finite number of mm");
}

TEST(ValidateParams, RefusesACothThatCannotWrapTheBall) {
  Params p;
  p.a = 75;
  p.A = 70;
  expectRefused(p, "A (cloth triangle side) = 70 mm cannot hold the ball with a = 75 mm");
  expectRefused(p, "A/sqrt(3) = 40.4 mm");
  expectRefused(p, "a/sqrt(3) = 43.3 mm");
  p.A = 75;  // equal: the cloth lies flat
  expectRefused(p, "necessary condition A > a");
  p.A = 75.5;
  EXPECT_FALSE(validate(p).has_value());
}

TEST(ValidateGrid, NamesTheBadValue) {
  EXPECT_FALSE(validate(Grid{}).has_value());
  EXPECT_FALSE(validate(Grid{10, 2.5}).has_value());
  auto e = validate(Grid{0, 4});
  ASSERT_TRUE(e);
  EXPECT_NE(e->find("grid range must be > 0 mm (got 0)"), std::string::npos) << *e;
  e = validate(Grid{20, -4});
  ASSERT_TRUE(e);
  EXPECT_NE(e->find("grid step must be > 0 mm (got -4)"), std::string::npos) << *e;
  e = validate(Grid{20, 3});
  ASSERT_TRUE(e);
  EXPECT_NE(e->find("grid step 3 mm must divide 2 * range = 40 mm"), std::string::npos) << *e;
  e = validate(Grid{20, 0.01});
  ASSERT_TRUE(e);
  EXPECT_NE(e->find("4001 values per axis; at most 1001"), std::string::npos) << *e;
  e = validate(Grid{std::nan(""), 1});
  ASSERT_TRUE(e);
  EXPECT_NE(e->find("grid range must be a finite number of mm"), std::string::npos) << *e;
}

TEST(GridValues, RunExactlyFromMinusRangeToRange) {
  const auto v = gridValues(Grid{});
  ASSERT_EQ(v.size(), 11u);
  for (std::size_t j = 0; j < v.size(); ++j) EXPECT_EQ(v[j], -20.0 + 4.0 * j);
  const auto w = gridValues(Grid{1.5, 0.3});
  ASSERT_EQ(w.size(), 11u);
  EXPECT_EQ(w.front(), -1.5);
  EXPECT_EQ(w.back(), 1.5);
  for (std::size_t j = 0; j < w.size(); ++j) EXPECT_EQ(w[j], -w[w.size() - 1 - j]);
}

}  // namespace
}  // namespace ballcloth::model
