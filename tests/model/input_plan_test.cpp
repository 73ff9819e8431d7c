#include "model/input_plan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "model/spin_plan.h"

namespace ballcloth::model {
namespace {

constexpr double kPi = std::numbers::pi;

LinearMap benchMap() { return LinearMap{1.6, idealB()}; }

Orbit makeOrbit(OrbitType type, double param, double amplitudeMm = 10.0) {
  return Orbit{type, param, amplitudeMm, 0.5};
}

// The brute-force peak: the largest |z_i| over a dense sweep of one period.
Eigen::Vector2d sweptPeak(const InputPlan& plan) {
  Eigen::Vector2d peak = Eigen::Vector2d::Zero();
  const double T = plan.orbit().periodS();
  const int n = 200000;
  for (int i = 0; i < n; ++i) peak = peak.cwiseMax(plan.inputAt(i * T / n).cwiseAbs());
  return peak;
}

TEST(InputPlan, IsTheLinearInverseOfTheOrbit) {
  const LinearMap map = benchMap();
  const InputPlan plan(makeOrbit(OrbitType::kLissajous, 1.5), map);
  for (double t = 0.0; t < 5.0; t += 0.013) {
    const InputSample s = plan.sampleAt(t);
    EXPECT_LT((s.uMm - map.inverse(plan.orbit().at(t))).norm(), 1e-12);
    EXPECT_LT((map.forward(s.uMm) - s.XcrMm).norm(), 1e-12);
    EXPECT_EQ(plan.inputAt(t), s.uMm);
  }
}

// Circle through the ideal B: the same sinusoids as the spin plan.
TEST(InputPlan, CircleAgreesWithTheSpinPlan) {
  SpinRequest r;
  r.k = 1.6;
  r.omegaDegPerS = 20.0;
  const SpinPlan spin = planSpin(r);
  const InputPlan plan(spin.orbit(), benchMap());
  for (double t = 0.0; t < 4.0; t += 0.05)
    EXPECT_LT((plan.inputAt(t) - spin.inputAt(t)).norm(), 1e-12);
  EXPECT_NEAR(plan.peakMm()(0), spin.PMm, 1e-12);
  EXPECT_NEAR(plan.peakMm()(1), spin.PMm, 1e-12);
}

TEST(InputPlan, PeakMatchesADenseSweep) {
  for (const Orbit& o :
       {makeOrbit(OrbitType::kLine, 0.0), makeOrbit(OrbitType::kLine, kPi / 3),
        makeOrbit(OrbitType::kEllipse, 1.0 / 3), makeOrbit(OrbitType::kEllipse, 4.0 / 3),
        makeOrbit(OrbitType::kLissajous, 0.5), makeOrbit(OrbitType::kLissajous, 2.0 / 3),
        makeOrbit(OrbitType::kLissajous, 1.5), makeOrbit(OrbitType::kLissajous, 2.0),
        makeOrbit(OrbitType::kCircle, 0.0)}) {
    const InputPlan plan(o, benchMap());
    const Eigen::Vector2d swept = sweptPeak(plan);
    // The sweep can only undershoot, by at most A |M| (1 - cos(pi kappa / n)) ~ 1e-8 mm.
    EXPECT_NEAR(plan.peakMm()(0), swept(0), 1e-6) << toString(o.type) << " " << o.param;
    EXPECT_NEAR(plan.peakMm()(1), swept(1), 1e-6) << toString(o.type) << " " << o.param;
    EXPECT_GE(plan.peakMm()(0), swept(0) - 1e-12);
    EXPECT_TRUE(plan.fits());
    EXPECT_TRUE(plan.travelMessage().empty());
  }
}

TEST(InputPlan, TravelLimitIsChecked) {
  const InputPlan plan(makeOrbit(OrbitType::kLine, kPi / 2, 40.0), benchMap());
  EXPECT_FALSE(plan.fits());
  EXPECT_GT(plan.peakMm().maxCoeff(), 20.0);
  EXPECT_NE(plan.travelMessage().find("travel limit"), std::string::npos);
  // u = (1/k) B^-1 (0, 40 sin th) = 25 sin th (1, 1): both fingers peak at 25 mm, so the largest
  // amplitude that fits is 40 * 20 / 25 = 32 mm, and the plan says so.
  EXPECT_NEAR(plan.peakMm()(0), 25.0, 1e-12);
  EXPECT_NEAR(plan.peakMm()(1), 25.0, 1e-12);
  EXPECT_NE(plan.travelMessage().find("reduce the amplitude to at most 32 mm"), std::string::npos)
      << plan.travelMessage();
  const double suggested = 32.0;
  const InputPlan atLimit(makeOrbit(OrbitType::kLine, kPi / 2, suggested), benchMap());
  EXPECT_NEAR(atLimit.peakMm().maxCoeff(), 20.0, 1e-9);
  // A tighter limit flips a plan that fit.
  EXPECT_FALSE(InputPlan(makeOrbit(OrbitType::kCircle, 0.0), benchMap(), 5.0).fits());
}

TEST(InputPlan, SamplesAtTheRate) {
  const InputPlan plan(makeOrbit(OrbitType::kCircle, 0.0), benchMap());
  const auto samples = plan.sample(2.0, 50.0);
  ASSERT_EQ(samples.size(), 101u);
  EXPECT_DOUBLE_EQ(samples.back().tS, 2.0);
  EXPECT_DOUBLE_EQ(samples[7].tS, 7.0 / 50.0);
  EXPECT_EQ(plan.sample(0.0, 10.0).size(), 1u);
  EXPECT_THROW(plan.sample(-1.0, 10.0), std::invalid_argument);
  EXPECT_THROW(plan.sample(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(plan.sample(1e9, 1e3), std::invalid_argument);
}

TEST(InputPlan, BadInputIsRefused) {
  EXPECT_THROW(InputPlan(Orbit{OrbitType::kCircle, 0.0, 10.0, 0.0}, benchMap()),
               std::invalid_argument);
  EXPECT_THROW(InputPlan(makeOrbit(OrbitType::kCircle, 0.0), LinearMap{0.0, idealB()}),
               std::invalid_argument);
  Eigen::Matrix2d singular;
  singular << 1, 1, 0, 0;
  EXPECT_THROW(InputPlan(makeOrbit(OrbitType::kCircle, 0.0), LinearMap{1.0, singular}),
               std::invalid_argument);
  EXPECT_THROW(InputPlan(makeOrbit(OrbitType::kCircle, 0.0), benchMap(), -1.0),
               std::invalid_argument);
  try {
    InputPlan(makeOrbit(OrbitType::kLissajous, -1.0), benchMap());
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("kappa"), std::string::npos);
  }
}

}  // namespace
}  // namespace ballcloth::model
