#include "model/exact_input_plan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "model/equilibrium_solver.h"
#include "model/spin_plan.h"

namespace ballcloth::model {
namespace {

class ExactInputPlanTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fit_ = fitLinearMap(params_);
    ASSERT_TRUE(fit_.ok) << fit_.error;
  }
  // The circle of 30 deg/s at 1.1 Hz on the bench: C = 11.9 mm, beyond the linear map's ~10 mm.
  Orbit circle(double CMm = 11.9, double fHz = 1.1) const {
    return Orbit{OrbitType::kCircle, 0.0, CMm, fHz};
  }
  Params params_;
  EquilibriumSolver solver_{params_};
  LinearFit fit_;
};

// Independent check: at times that are neither nodes nor midpoints, a cold equilibrium solve of
// the planned input lands on the reference circle; the linear input misses it by far more.
TEST_F(ExactInputPlanTest, TheInputDrawsTheReferenceCircle) {
  const Orbit o = circle();
  const ExactPlan exact = planExactInput(o, fit_.map, params_);
  ASSERT_TRUE(exact.ok) << exact.error;
  ASSERT_TRUE(exact.plan.has_value());
  EXPECT_TRUE(exact.plan->spline() != nullptr);
  EXPECT_TRUE(exact.plan->fits());
  const InputPlan linear(o, fit_.map);
  double exactMiss = 0.0;
  double linearMiss = 0.0;
  for (int i = 0; i < 37; ++i) {
    const double t = o.periodS() * (i + 0.29) / 37;
    const Equilibrium e = solver_.solve(exact.plan->inputAt(t));
    const Equilibrium l = solver_.solve(linear.inputAt(t));
    ASSERT_TRUE(e.ok() && l.ok()) << e.reason << l.reason;
    exactMiss = std::max(exactMiss, (e.Xc - o.at(t)).norm());
    linearMiss = std::max(linearMiss, (l.Xc - o.at(t)).norm());
  }
  // N = 256 nodes over a 75 mm path: h^4 interpolation error far below a micrometre.
  EXPECT_LT(exactMiss, 1e-4);
  EXPECT_GT(linearMiss, 0.5) << "the linear map is off at C = 11.9 mm";
  EXPECT_NEAR(exact.report.linearContactErrorMm, linearMiss, 0.1 * linearMiss);
  EXPECT_LE(exact.report.maxContactErrorMm, 1e-4);
  EXPECT_LE(exact.report.maxInputErrorMm, 1e-4);
  EXPECT_EQ(exact.report.points, 256);
  // The peak speed against central differences of the planned input.
  double fastest = 0.0;
  for (int i = 0; i < 4096; ++i) {
    const double t = o.periodS() * i / 4096;
    const Eigen::Vector2d v =
        (exact.plan->inputAt(t + 1e-6) - exact.plan->inputAt(t - 1e-6)) / 2e-6;
    fastest = std::max(fastest, v.cwiseAbs().maxCoeff());
  }
  EXPECT_NEAR(exact.report.peakSpeedMmPerS, fastest, 1e-3 * fastest);
  EXPECT_GT(exact.report.seconds, 0.0);
  // Warm starts: about one or two Newton steps per point (nodes and midpoints).
  EXPECT_LT(exact.report.newtonIterations, 3 * 2 * 256);
}

// The midpoint check is real: with few points the error grows as h^4 and the tolerance trips.
TEST_F(ExactInputPlanTest, MidpointErrorShrinksWithMorePointsAndIsChecked) {
  const Orbit o = circle();
  ExactPlanOptions coarse;
  coarse.points = 8;
  coarse.maxContactErrorMm = 1.0;
  ExactPlanOptions fine = coarse;
  fine.points = 16;
  const ExactPlan a = planExactInput(o, fit_.map, params_, 20.0, coarse);
  const ExactPlan b = planExactInput(o, fit_.map, params_, 20.0, fine);
  ASSERT_TRUE(a.ok && b.ok) << a.error << b.error;
  const double ratio = a.report.maxContactErrorMm / b.report.maxContactErrorMm;
  EXPECT_GT(ratio, 8.0);
  EXPECT_LT(ratio, 32.0);
  coarse.maxContactErrorMm = 0.5 * a.report.maxContactErrorMm;
  const ExactPlan tight = planExactInput(o, fit_.map, params_, 20.0, coarse);
  EXPECT_FALSE(tight.ok);
  EXPECT_EQ(tight.status, ExactPlanStatus::kInterpolationOff);
  EXPECT_NE(tight.error.find("use more points"), std::string::npos);
}

// Inside the linear range the exact and the linear input nearly agree; the spin plan's sinusoids
// are the linear one (model/spin_plan.h).
TEST_F(ExactInputPlanTest, SmallCirclesNearlyMatchTheLinearPlan) {
  const Orbit o = circle(3.0, 0.5);
  const ExactPlan exact = planExactInput(o, fit_.map, params_);
  ASSERT_TRUE(exact.ok) << exact.error;
  const InputPlan linear(o, fit_.map);
  for (double t : {0.0, 0.4, 1.3}) {
    EXPECT_LT((exact.plan->inputAt(t) - linear.inputAt(t)).norm(), 0.1 * 3.0 / fit_.map.k);
  }
  EXPECT_NEAR(exact.plan->peakMm().maxCoeff(), linear.peakMm().maxCoeff(),
              0.1 * linear.peakMm().maxCoeff());
}

TEST_F(ExactInputPlanTest, FailuresSayWhy) {
  const ExactPlan far = planExactInput(circle(150.0), fit_.map, params_);
  EXPECT_FALSE(far.ok);
  EXPECT_EQ(far.status, ExactPlanStatus::kInverseFailed);
  EXPECT_NE(far.error.find("no exact inverse at t = 0 s"), std::string::npos) << far.error;

  Orbit irrational{OrbitType::kLissajous, std::sqrt(2.0), 5.0, 0.5};
  EXPECT_EQ(planExactInput(irrational, fit_.map, params_).status, ExactPlanStatus::kNotPeriodic);

  ExactPlanOptions few;
  few.points = 3;
  const ExactPlan bad = planExactInput(circle(), fit_.map, params_, 20.0, few);
  EXPECT_EQ(bad.status, ExactPlanStatus::kInvalidInput);
  EXPECT_NE(bad.error.find("8 to 65536 points"), std::string::npos);
  Params p;
  p.R = 0;
  EXPECT_EQ(planExactInput(circle(), fit_.map, p).status, ExactPlanStatus::kInvalidInput);
  EXPECT_EQ(planExactInput(circle(), LinearMap{}, params_).status, ExactPlanStatus::kInvalidInput);
}

// The travel check runs on the interpolated input.
TEST_F(ExactInputPlanTest, TravelIsCheckedOnTheExactInput) {
  const ExactPlan exact = planExactInput(circle(), fit_.map, params_, 5.0);
  ASSERT_TRUE(exact.ok) << exact.error;
  EXPECT_FALSE(exact.plan->fits());
  EXPECT_GT(exact.plan->peakMm().maxCoeff(), 5.0);
  EXPECT_NE(exact.plan->travelMessage().find("beyond the travel limit of 5 mm"), std::string::npos);
}

}  // namespace
}  // namespace ballcloth::model
