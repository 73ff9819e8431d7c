#include "model/spin_plan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "model/evaluation.h"
#include "model/linear_map.h"
#include "model/rolling.h"

namespace ballcloth::model {
namespace {

constexpr double kPi = std::numbers::pi;

SpinRequest bench(double omegaDegPerS = 30.0, double fHz = 0.5) {
  SpinRequest r;
  r.R = 30.0;
  r.k = 1.6;
  r.omegaDegPerS = omegaDegPerS;
  r.fHz = fHz;
  return r;
}

TEST(SpinPlan, IdealBIsTheFittedShape) {
  const Eigen::Matrix2d B = idealB();
  EXPECT_NEAR(B.col(0).norm(), 1.0, 1e-15);
  EXPECT_NEAR(B.col(1).norm(), 1.0, 1e-15);
  // Raising z1 pushes the ball towards (+0.87, +0.50), z2 towards (-0.87, +0.50).
  EXPECT_NEAR(B(0, 0), 0.866, 1e-3);
  EXPECT_NEAR(B(1, 0), 0.5, 1e-15);
  EXPECT_NEAR(B(0, 1), -0.866, 1e-3);
}

TEST(SpinPlan, GeometryOfTheModel) {
  const SpinPlan p = planSpin(bench());
  ASSERT_TRUE(p.ok) << p.error;
  const double R = 30.0, omega = 30.0 * kPi / 180.0, f = 0.5;
  const double w = omega / (2 * kPi * f);
  EXPECT_NEAR(p.w, w, 1e-15);
  EXPECT_NEAR(p.CMm, R * std::sqrt(w * w + 2 * w), 1e-12);
  EXPECT_NEAR(p.RcMm, R * p.CMm / std::sqrt(R * R + p.CMm * p.CMm), 1e-12);
  EXPECT_NEAR(p.axisTiltRad, std::atan(p.CMm / R), 1e-15);
  // C is chosen so that one revolution turns the ball by omega / f.
  EXPECT_NEAR(p.dthetaRadPerCycle, omega / f, 1e-12);
  EXPECT_NEAR(p.phaseRad(0), 5 * kPi / 6, 1e-12);
  EXPECT_NEAR(p.phaseRad(1), 7 * kPi / 6, 1e-12);
  EXPECT_NEAR(p.amplitudeMm(0), p.amplitudeMm(1), 1e-12);
  EXPECT_DOUBLE_EQ(p.PMm, p.amplitudeMm.maxCoeff());
  EXPECT_LT((p.axisAt(0.0) - Eigen::Vector3d(p.CMm, 0, R).normalized()).norm(), 1e-15);
  EXPECT_NEAR(p.axisAt(0.77).norm(), 1.0, 1e-15);
  EXPECT_EQ(p.orbit().type, OrbitType::kCircle);
  EXPECT_DOUBLE_EQ(p.orbit().amplitudeMm, p.CMm);
}

// The sinusoids against the general inverse u = (1/k) B^-1 Xc(t) at many t, for the ideal B and
// for a fitted-looking B whose two fingers get different amplitudes.
TEST(SpinPlan, SinusoidsMatchTheGeneralInverse) {
  Eigen::Matrix2d fitted;
  fitted << 0.861, -0.872, 0.509, 0.49;
  fitted.col(0).normalize();
  fitted.col(1).normalize();
  for (const Eigen::Matrix2d& B : {idealB(), fitted}) {
    SpinRequest r = bench(45.0, 0.7);
    r.B = B;
    const SpinPlan p = planSpin(r);
    ASSERT_TRUE(p.ok);
    const LinearMap map{r.k, B};
    for (int i = 0; i <= 1000; ++i) {
      const double t = i * 0.00731;
      const Eigen::Vector2d general = map.inverse(p.contactAt(t));
      EXPECT_LT((p.inputAt(t) - general).norm(), 1e-12) << "t=" << t;
      EXPECT_LT((map.forward(p.inputAt(t)) - p.contactAt(t)).norm(), 1e-12);
    }
  }
}

// The ideal amplitude from B^-1 = [[1/sqrt3, 1], [-1/sqrt3, 1]]: P = 2C / (sqrt3 k).
TEST(SpinPlan, IdealAmplitude) {
  const SpinPlan p = planSpin(bench());
  EXPECT_NEAR(p.PMm, 2 * p.CMm / (std::sqrt(3.0) * 1.6), 1e-12);
  // Brute force: the largest |z_i| over a fine sweep of one period.
  double peak = 0.0;
  for (int i = 0; i < 100000; ++i)
    peak = std::max(peak, p.inputAt(i * 2.0 / 100000).cwiseAbs().maxCoeff());
  EXPECT_NEAR(peak, p.PMm, 1e-6);
}

// Integrating the rolling constraint along the planned circle reproduces the planned dtheta and
// axis tilt.
TEST(SpinPlan, PlannedCircleSpinsAtTheTarget) {
  for (double omegaDegPerS : {5.0, 30.0, 80.0}) {
    const SpinPlan p = planSpin(bench(omegaDegPerS));
    ASSERT_TRUE(p.ok);
    const auto path = [&](double t) { return p.contactAt(t); };
    const Eigen::Quaterniond Q =
        integrateRolling(path, p.request.R, 0.0, 1.0 / p.request.fHz, 20000);
    const AxisAngle a = netRotation(Eigen::Quaterniond::Identity(), Q);
    EXPECT_NEAR(a.angleRad, p.dthetaRadPerCycle, 1e-7);
    EXPECT_NEAR(std::acos(a.axis.z()), p.axisTiltRad, 1e-6);
  }
}

TEST(SpinPlan, TravelTradeoff) {
  // 30 deg/s at 0.5 Hz with k = 1.6 needs P ~ 13 mm: fits in 20 mm.
  const SpinPlan fits = planSpin(bench(30.0, 0.5));
  EXPECT_TRUE(fits.fits);
  EXPECT_LT(fits.fMinHz, 0.5);
  // 120 deg/s at 0.25 Hz does not: P > 20 mm, and the plan says which f would do.
  const SpinPlan tooBig = planSpin(bench(120.0, 0.25));
  ASSERT_TRUE(tooBig.ok);
  EXPECT_FALSE(tooBig.fits);
  EXPECT_GT(tooBig.PMm, 20.0);
  EXPECT_GT(tooBig.fMinHz, 0.25);
  // At fMin P is exactly the limit (independently: spinAmplitudeMm, and a re-plan at fMin).
  EXPECT_NEAR(spinAmplitudeMm(tooBig.request, tooBig.fMinHz), 20.0, 1e-9);
  const SpinPlan atMin = planSpin(bench(120.0, tooBig.fMinHz));
  EXPECT_NEAR(atMin.PMm, 20.0, 1e-9);
  EXPECT_TRUE(planSpin(bench(120.0, tooBig.fMinHz * 1.001)).fits);
  EXPECT_FALSE(planSpin(bench(120.0, tooBig.fMinHz * 0.999)).fits);
  ASSERT_FALSE(tooBig.warnings.empty());
  EXPECT_EQ(tooBig.warnings.front().code, SpinWarningCode::kExceedsTravel);
  EXPECT_EQ(tooBig.warnings.front().PMm, tooBig.PMm);
  EXPECT_EQ(tooBig.warnings.front().fMinHz, tooBig.fMinHz);
  EXPECT_NE(describe(tooBig.warnings.front()).find("travel limit"), std::string::npos);
  // The trade-off table: sorted by f, P falling as f rises, fits exactly from fMin on.
  ASSERT_GE(tooBig.tradeoff.size(), 5u);
  for (std::size_t i = 1; i < tooBig.tradeoff.size(); ++i) {
    EXPECT_GT(tooBig.tradeoff[i].fHz, tooBig.tradeoff[i - 1].fHz);
    EXPECT_LT(tooBig.tradeoff[i].PMm, tooBig.tradeoff[i - 1].PMm);
  }
  for (const TradeoffPoint& pt : tooBig.tradeoff) {
    EXPECT_EQ(pt.fits, pt.fHz >= tooBig.fMinHz * (1 - 1e-12)) << pt.fHz;
    EXPECT_NEAR(pt.PMm, spinAmplitudeMm(tooBig.request, pt.fHz), 1e-12);
  }
}

TEST(SpinPlan, ZeroSpinIsAStandstill) {
  const SpinPlan p = planSpin(bench(0.0));
  ASSERT_TRUE(p.ok);
  EXPECT_EQ(p.CMm, 0.0);
  EXPECT_EQ(p.PMm, 0.0);
  EXPECT_TRUE(p.fits);
  EXPECT_EQ(p.fMinHz, 0.0);
  EXPECT_EQ(p.inputAt(0.3), Eigen::Vector2d::Zero());
}

TEST(SpinPlan, WarnsBeyondTheLinearRangeAndAtHalfATurnPerCycle) {
  const SpinPlan p = planSpin(bench(100.0, 0.5));  // 200 deg per cycle, C ~ 41 mm
  ASSERT_TRUE(p.ok);
  bool linear = false, aliasing = false;
  for (const SpinWarning& w : p.warnings) {
    if (w.code == SpinWarningCode::kBeyondLinearMap) {
      linear = true;
      EXPECT_EQ(w.CMm, p.CMm);
      EXPECT_EQ(w.limitMm, 10.0);
      EXPECT_NE(describe(w).find("linear map"), std::string::npos);
    }
    if (w.code == SpinWarningCode::kAmbiguousCycle) {
      aliasing = true;
      EXPECT_NEAR(w.dthetaDeg, 200.0, 1e-9);
      EXPECT_NE(describe(w).find("180 deg"), std::string::npos);
    }
  }
  EXPECT_TRUE(linear);
  EXPECT_TRUE(aliasing);
  EXPECT_TRUE(planSpin(bench(5.0, 0.5)).warnings.empty());
}

// The default everywhere (device/recording/session_plan.h) is section 6's worked example: 10 deg/s
// at 0.5 Hz, C = R sqrt(w^2 + 2w) with w = 1/18, i.e. 10.14 mm on R = 30 mm. It fits the travel
// and the fingers' speed; its one note is that C is just past the linear map's 10 mm.
TEST(SpinPlan, ThePapersWorkedExampleFitsTheTravelAndTheSpeed) {
  SpinRequest r = bench(10.0, 0.5);
  r.k = 0.72;  // the bench's fitted gain (a = 75, A = 150, R = 30 mm)
  const SpinPlan p = planSpin(r);
  ASSERT_TRUE(p.ok);
  EXPECT_NEAR(p.CMm, 30.0 * std::sqrt(1.0 / 324.0 + 1.0 / 9.0), 1e-12);
  EXPECT_TRUE(p.fits);
  EXPECT_LE(p.peakSpeedMmPerS, p.request.maxSpeedMmPerS);
  ASSERT_EQ(p.warnings.size(), 1u);
  EXPECT_EQ(p.warnings.front().code, SpinWarningCode::kBeyondLinearMap);
  // Within the 10 mm the note goes.
  r.omegaDegPerS = 9.5;  // C = 9.9 mm
  EXPECT_TRUE(planSpin(r).warnings.empty()) << describe(planSpin(r).warnings.front());
}

// The English text of each code, with its numbers (the CLI prints these unchanged).
TEST(SpinPlan, EveryWarningCodeHasItsEnglishText) {
  SpinWarning w;
  w.PMm = 23.5;
  w.zLimitMm = 20;
  w.fHz = 0.3;
  w.omegaDegPerS = 60;
  w.fMinHz = 0.41;
  w.CMm = 11.9;
  w.limitMm = 10;
  w.dthetaDeg = 200;
  w.speedMmPerS = 132.2;
  w.maxSpeedMmPerS = 100;
  for (SpinWarningCode code : kAllSpinWarningCodes) {
    w.code = code;
    EXPECT_FALSE(describe(w).empty());
  }
  w.code = SpinWarningCode::kExceedsTravel;
  EXPECT_EQ(describe(w),
            "P = 23.5 mm exceeds the travel limit of 20.0 mm at f = 0.3 Hz; for 60 deg/s use f >= "
            "0.41 Hz (higher f shrinks the circle but makes slip on the cloth more likely)");
  w.code = SpinWarningCode::kBeyondLinearMap;
  EXPECT_EQ(describe(w),
            "C = 11.9 mm is beyond the ~10 mm where the linear map holds; the real circle will "
            "differ from the plan");
  w.code = SpinWarningCode::kAmbiguousCycle;
  EXPECT_EQ(describe(w),
            "the ball turns 200 deg per cycle, 180 deg or more: the net rotation of one cycle "
            "cannot tell the spin's size or sign; raise f");
  w.code = SpinWarningCode::kExceedsSpeed;
  EXPECT_EQ(describe(w),
            "the fingers must move at up to 132 mm/s at f = 0.3 Hz, faster than the hand's limit "
            "of 100 mm/s: the hand slows them, the circle shrinks and the spin falls short");
}

// The peak finger speed against a central difference of the planned input, and the warning when
// it exceeds the hand's limit (30 deg/s at 1.1 Hz, docs/model.md section 6.5: 132 > 100 mm/s).
TEST(SpinPlan, ChecksThePeakFingerSpeed) {
  SpinRequest r = bench(30.0, 1.1);
  r.k = 0.72;  // the bench's fitted gain
  const SpinPlan p = planSpin(r);
  ASSERT_TRUE(p.ok);
  double fastest = 0.0;
  const double h = 1e-6;
  for (int i = 0; i < 20000; ++i) {
    const double t = i / (20000 * 1.1);
    const Eigen::Vector2d v = (p.inputAt(t + h) - p.inputAt(t - h)) / (2 * h);
    fastest = std::max(fastest, v.cwiseAbs().maxCoeff());
  }
  EXPECT_NEAR(p.peakSpeedMmPerS, fastest, 1e-4 * fastest);
  const auto speedWarning = [](const SpinPlan& plan) {
    return std::count_if(plan.warnings.begin(), plan.warnings.end(), [](const SpinWarning& w) {
      return w.code == SpinWarningCode::kExceedsSpeed;
    });
  };
  ASSERT_GT(p.peakSpeedMmPerS, 100.0);
  EXPECT_EQ(speedWarning(p), 1);
  r.maxSpeedMmPerS = 0.0;  // no check
  EXPECT_EQ(speedWarning(planSpin(r)), 0);
  r.maxSpeedMmPerS = 1.01 * p.peakSpeedMmPerS;
  EXPECT_EQ(speedWarning(planSpin(r)), 0);
  r.maxSpeedMmPerS = -1.0;
  EXPECT_FALSE(planSpin(r).ok);
}

TEST(SpinPlan, BadInputGetsAClearError) {
  const auto errorFor = [](SpinRequest r) {
    const SpinPlan p = planSpin(r);
    EXPECT_FALSE(p.ok);
    return p.error;
  };
  SpinRequest r = bench();
  r.R = 0.0;
  EXPECT_NE(errorFor(r).find("radius R"), std::string::npos);
  r = bench();
  r.k = -1.0;
  EXPECT_NE(errorFor(r).find("gain k"), std::string::npos);
  r = bench();
  r.fHz = 0.0;
  EXPECT_NE(errorFor(r).find("frequency f"), std::string::npos);
  r = bench();
  r.omegaDegPerS = std::nan("");
  EXPECT_NE(errorFor(r).find("finite"), std::string::npos);
  r.omegaDegPerS = INFINITY;
  EXPECT_NE(errorFor(r).find("finite"), std::string::npos);
  r = bench(-10.0);
  EXPECT_NE(errorFor(r).find(">= 0"), std::string::npos);
  r = bench();
  r.zLimitMm = 0.0;
  EXPECT_NE(errorFor(r).find("travel"), std::string::npos);
  r = bench();
  r.B << 1, 1, 0, 0;
  EXPECT_NE(errorFor(r).find("invertible"), std::string::npos);
}

}  // namespace
}  // namespace ballcloth::model
