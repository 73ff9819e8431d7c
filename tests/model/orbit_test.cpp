#include "model/orbit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ballcloth::model {
namespace {

constexpr double kPi = std::numbers::pi;

Orbit makeOrbit(OrbitType type, double param, double amplitudeMm = 10.0, double fHz = 0.5) {
  Orbit o;
  o.type = type;
  o.param = param;
  o.amplitudeMm = amplitudeMm;
  o.fHz = fHz;
  return o;
}

TEST(Orbit, NamesRoundTrip) {
  for (OrbitType t :
       {OrbitType::kLine, OrbitType::kEllipse, OrbitType::kLissajous, OrbitType::kCircle}) {
    const auto back = orbitTypeFromString(toString(t));
    ASSERT_TRUE(back.has_value()) << toString(t);
    EXPECT_EQ(*back, t);
  }
  EXPECT_FALSE(orbitTypeFromString("square").has_value());
  EXPECT_FALSE(orbitTypeFromString("Circle").has_value());
  EXPECT_FALSE(orbitTypeFromString("").has_value());
}

// The orbits of docs/model.md section 7 at the bench's 10 mm and 0.5 Hz, written out by hand.
TEST(Orbit, MatchesTheFormulasOfTheModel) {
  const double f = 0.5;
  for (double t : {0.0, 0.1, 0.37, 1.0, 1.9, 7.3}) {
    const double th = 2 * kPi * f * t;
    for (double phi : {0.0, kPi / 6, kPi / 3, kPi / 2}) {
      const Eigen::Vector2d p = makeOrbit(OrbitType::kLine, phi).at(t);
      EXPECT_NEAR(p.x(), 10 * std::cos(phi) * std::sin(th), 1e-12);
      EXPECT_NEAR(p.y(), 10 * std::sin(phi) * std::sin(th), 1e-12);
    }
    for (double eta : {1.0 / 3, 2.0 / 3, 1.0, 4.0 / 3}) {
      const Eigen::Vector2d p = makeOrbit(OrbitType::kEllipse, eta).at(t);
      EXPECT_NEAR(p.x(), 10 * std::sin(th - kPi / 2), 1e-12);
      EXPECT_NEAR(p.y(), 10 * eta * std::sin(th), 1e-12);
    }
    for (double kappa : {0.5, 2.0 / 3, 1.5, 2.0}) {
      const Eigen::Vector2d p = makeOrbit(OrbitType::kLissajous, kappa).at(t);
      EXPECT_NEAR(p.x(), 10 * std::sin(kappa * th - kPi / 2), 1e-12);
      EXPECT_NEAR(p.y(), 10 * std::sin(th), 1e-12);
    }
  }
}

TEST(Orbit, CircleRunsClockwiseWithRadiusAmplitude) {
  const Orbit o = makeOrbit(OrbitType::kCircle, 0.0, 7.5, 0.25);
  EXPECT_NEAR((o.at(0.0) - Eigen::Vector2d(7.5, 0.0)).norm(), 0.0, 1e-12);
  for (double t = 0.0; t < 4.0; t += 0.05) EXPECT_NEAR(o.at(t).norm(), 7.5, 1e-12);
  // A quarter period later the point is at -y: clockwise seen from above (z up).
  EXPECT_NEAR((o.at(1.0) - Eigen::Vector2d(0.0, -7.5)).norm(), 0.0, 1e-12);
  const Eigen::Vector2d p = o.at(0.3), v = o.velocityAt(0.3);
  EXPECT_LT(p.x() * v.y() - p.y() * v.x(), 0.0);  // negative angular momentum about +z
}

// Independent check of the closed-form derivative: a fourth-order central difference.
TEST(Orbit, VelocityMatchesFiniteDifferences) {
  const double h = 1e-3;
  for (const Orbit& o :
       {makeOrbit(OrbitType::kLine, kPi / 6), makeOrbit(OrbitType::kEllipse, 4.0 / 3),
        makeOrbit(OrbitType::kLissajous, 1.5, 12.0, 0.8),
        makeOrbit(OrbitType::kCircle, 0.0, 5.0, 2.0)}) {
    for (double t : {0.0, 0.21, 1.3, 3.77}) {
      const Eigen::Vector2d fd =
          (-o.at(t + 2 * h) + 8 * o.at(t + h) - 8 * o.at(t - h) + o.at(t - 2 * h)) / (12 * h);
      // Truncation ~ h^4 |x'''''| / 30 ~ 1e-12 * (2 pi f)^5 A: well below 1e-7 mm/s here.
      EXPECT_NEAR((o.velocityAt(t) - fd).norm(), 0.0, 1e-7) << toString(o.type) << " t=" << t;
    }
  }
}

TEST(Orbit, RepeatsAfterItsPeriod) {
  EXPECT_DOUBLE_EQ(makeOrbit(OrbitType::kCircle, 0.0).periodS(), 2.0);
  EXPECT_DOUBLE_EQ(makeOrbit(OrbitType::kLine, 0.3).periodS(), 2.0);
  EXPECT_DOUBLE_EQ(makeOrbit(OrbitType::kEllipse, 0.5).periodS(), 2.0);
  // kappa = p/q repeats after q turns of Ycr: 1/2 -> 2, 2/3 -> 3, 3/2 -> 2, 2 -> 1 (times 1/f).
  EXPECT_DOUBLE_EQ(makeOrbit(OrbitType::kLissajous, 0.5).periodS(), 4.0);
  EXPECT_DOUBLE_EQ(makeOrbit(OrbitType::kLissajous, 2.0 / 3).periodS(), 6.0);
  EXPECT_DOUBLE_EQ(makeOrbit(OrbitType::kLissajous, 0.6666666667).periodS(), 6.0);
  EXPECT_DOUBLE_EQ(makeOrbit(OrbitType::kLissajous, 1.5).periodS(), 4.0);
  EXPECT_DOUBLE_EQ(makeOrbit(OrbitType::kLissajous, 2.0).periodS(), 2.0);
  EXPECT_TRUE(std::isinf(makeOrbit(OrbitType::kLissajous, std::numbers::sqrt2).periodS()));

  for (const Orbit& o :
       {makeOrbit(OrbitType::kLissajous, 2.0 / 3), makeOrbit(OrbitType::kLissajous, 0.5),
        makeOrbit(OrbitType::kEllipse, 1.0 / 3)}) {
    const double T = o.periodS();
    for (double t : {0.0, 0.4, 1.7}) {
      EXPECT_NEAR((o.at(t + T) - o.at(t)).norm(), 0.0, 1e-9);
    }
    // ... and not earlier at a whole number of Ycr turns (the period is the smallest one).
    if (T > 1.0 / o.fHz) {
      EXPECT_GT((o.at(0.4 + T - 1.0 / o.fHz) - o.at(0.4)).norm(), 1e-3);
    }
  }
}

TEST(Orbit, ValidateNamesTheBadField) {
  EXPECT_FALSE(validate(makeOrbit(OrbitType::kCircle, 0.0)).has_value());
  auto e = validate(makeOrbit(OrbitType::kCircle, 0.0, 10.0, 0.0));
  ASSERT_TRUE(e.has_value());
  EXPECT_NE(e->find("frequency"), std::string::npos);
  e = validate(makeOrbit(OrbitType::kLine, 0.0, -1.0));
  ASSERT_TRUE(e.has_value());
  EXPECT_NE(e->find("amplitude"), std::string::npos);
  e = validate(makeOrbit(OrbitType::kLine, std::nan("")));
  ASSERT_TRUE(e.has_value());
  EXPECT_NE(e->find("parameter"), std::string::npos);
  e = validate(makeOrbit(OrbitType::kLissajous, 0.0));
  ASSERT_TRUE(e.has_value());
  EXPECT_NE(e->find("kappa"), std::string::npos);
  EXPECT_TRUE(validate(makeOrbit(OrbitType::kCircle, 0.0, 10.0, INFINITY)).has_value());
}

}  // namespace
}  // namespace ballcloth::model
