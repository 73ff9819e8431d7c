#include "device/simulation/servo_motion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace ballcloth::device {
namespace {

// Closed-form trapezoid from rest at 0 to rest at D > vMax^2 / aMax: the independent check.
double trapezoidPosition(double D, double vMax, double aMax, double t) {
  const double tA = vMax / aMax;
  const double T = D / vMax + tA;
  if (t <= 0.0) return 0.0;
  if (t < tA) return 0.5 * aMax * t * t;
  if (t < T - tA) return 0.5 * aMax * tA * tA + vMax * (t - tA);
  if (t < T) return D - 0.5 * aMax * (T - t) * (T - t);
  return D;
}

TEST(ServoMotion, UnlimitedProfileReachesTheGoalInOneStep) {
  ServoMotion m;
  m.setGoal(12.5);
  m.step(0.001);
  EXPECT_DOUBLE_EQ(m.position(), 12.5);
  EXPECT_FALSE(m.moving());
}

TEST(ServoMotion, VelocityLimitOnlyMovesAtConstantSpeed) {
  ServoMotion m(ServoProfile{100.0, 0.0});
  m.setGoal(50.0);
  for (int i = 0; i < 100; ++i) m.step(0.001);
  EXPECT_NEAR(m.position(), 10.0, 1e-9);
  EXPECT_DOUBLE_EQ(m.velocity(), 100.0);
  for (int i = 0; i < 500; ++i) m.step(0.001);
  EXPECT_DOUBLE_EQ(m.position(), 50.0);
  EXPECT_FALSE(m.moving());
}

TEST(ServoMotion, TrapezoidMatchesTheClosedForm) {
  const double D = 40.0, vMax = 80.0, aMax = 400.0;  // 0.2 s ramps, 0.3 s cruise
  ServoMotion m(ServoProfile{vMax, aMax});
  m.setGoal(D);
  const double dt = 0.001;
  double maxError = 0.0;
  double previousV = 0.0;
  for (int i = 1; i <= 800; ++i) {
    m.step(dt);
    maxError =
        std::max(maxError, std::abs(m.position() - trapezoidPosition(D, vMax, aMax, i * dt)));
    EXPECT_LE(std::abs(m.velocity()), vMax + 1e-9);
    EXPECT_LE(std::abs(m.velocity() - previousV), aMax * dt + 1e-9) << "at step " << i;
    previousV = m.velocity();
  }
  // Discretisation at 1 ms steps: a fraction of a millimetre at most.
  EXPECT_LT(maxError, 0.25);
  EXPECT_DOUBLE_EQ(m.position(), D);
  EXPECT_FALSE(m.moving());
}

TEST(ServoMotion, LargeStepsAreSplitAndStillLandOnTheGoal) {
  ServoMotion fine(ServoProfile{80.0, 400.0});
  ServoMotion coarse(ServoProfile{80.0, 400.0});
  fine.setGoal(-30.0);
  coarse.setGoal(-30.0);
  for (int i = 0; i < 250; ++i) fine.step(0.001);
  coarse.step(0.25);
  EXPECT_NEAR(coarse.position(), fine.position(), 1e-6);
  coarse.step(1.0);
  EXPECT_DOUBLE_EQ(coarse.position(), -30.0);
}

TEST(ServoMotion, GoalReversalMidMotionRespectsTheAccelerationLimit) {
  const double aMax = 500.0;
  ServoMotion m(ServoProfile{100.0, aMax});
  m.setGoal(20.0);
  for (int i = 0; i < 100; ++i) m.step(0.001);
  ASSERT_GT(m.velocity(), 40.0);
  m.setGoal(-5.0);
  double previousV = m.velocity();
  const double expectedPeak = m.position() + m.velocity() * m.velocity() / (2.0 * aMax);
  double peak = m.position();
  for (int i = 0; i < 2000; ++i) {
    m.step(0.001);
    EXPECT_LE(std::abs(m.velocity() - previousV), aMax * 0.001 + 1e-9);
    previousV = m.velocity();
    peak = std::max(peak, m.position());
  }
  // It overshoots the reversal point while braking (v^2 / 2a beyond it), then settles on the goal.
  EXPECT_NEAR(peak, expectedPeak, 0.05);
  EXPECT_DOUBLE_EQ(m.position(), -5.0);
}

TEST(ServoMotion, HoldStopsWhereItIs) {
  ServoMotion m(ServoProfile{100.0, 1000.0});
  m.setGoal(50.0);
  for (int i = 0; i < 50; ++i) m.step(0.001);
  const double here = m.position();
  m.hold();
  m.step(0.1);
  EXPECT_DOUBLE_EQ(m.position(), here);
  EXPECT_DOUBLE_EQ(m.goal(), here);
}

TEST(ServoMotion, NonFiniteGoalsAndStepsAreIgnored) {
  ServoMotion m(ServoProfile{100.0, 1000.0}, 3.0);
  m.setGoal(std::nan(""));
  m.step(std::nan(""));
  m.step(-1.0);
  EXPECT_DOUBLE_EQ(m.position(), 3.0);
  EXPECT_DOUBLE_EQ(m.goal(), 3.0);
}

TEST(ServoMotion, DynamixelRegisterUnits) {
  // Profile Velocity 100 = 22.9 rev/min; Profile Acceleration 10 = 2145.77 rev/min^2.
  const ServoProfile ticks = profileFromDynamixel(100, 10, 4096.0);
  EXPECT_NEAR(ticks.maxVelocity, 22.9 / 60.0 * 4096.0, 1e-9);
  EXPECT_NEAR(ticks.maxAcceleration, 2145.77 / 3600.0 * 4096.0, 1e-9);
  const ServoProfile unlimited = profileFromDynamixel(0, 0, 4096.0);
  EXPECT_EQ(unlimited.maxVelocity, 0.0);
  EXPECT_EQ(unlimited.maxAcceleration, 0.0);
}

TEST(ServoMotion, BadProfilesAreRefusedByName) {
  EXPECT_NE(validate(ServoProfile{-1.0, 0.0})->find("maxVelocity"), std::string::npos);
  EXPECT_NE(validate(ServoProfile{0.0, std::nan("")})->find("maxAcceleration"), std::string::npos);
  EXPECT_THROW(ServoMotion(ServoProfile{-1.0, 0.0}), std::invalid_argument);
}

TEST(ServoMotion, LagIsFirstOrderWithItsTimeConstant) {
  ServoMotion m(ServoProfile{}, 0.0, ServoDrive{0.02, 0.0});
  m.setGoal(10.0);
  const double dt = 0.001;
  for (int i = 0; i < 20; ++i) m.step(dt);
  // After one time constant of a unit step: 1 - 1/e of the way (the profile is unlimited).
  EXPECT_NEAR(m.position(), 10.0 * (1.0 - std::exp(-1.0)), 1e-9);
  EXPECT_TRUE(m.moving());
  for (int i = 0; i < 480; ++i) m.step(dt);
  EXPECT_NEAR(m.position(), 10.0, 1e-9);
  EXPECT_DOUBLE_EQ(m.output(), m.position());  // no backlash
}

TEST(ServoMotion, BacklashHoldsTheFingertipUntilTheHornHasTravelledBack) {
  ServoMotion m(ServoProfile{}, 0.0, ServoDrive{0.0, 0.4});
  m.setGoal(5.0);
  m.step(0.001);
  EXPECT_DOUBLE_EQ(m.position(), 5.0);
  EXPECT_DOUBLE_EQ(m.output(), 4.8);  // dragged behind by half the dead band
  // Reversing: nothing moves at the fingertip until the horn has come back the full 0.4 mm.
  m.setGoal(4.7);
  m.step(0.001);
  EXPECT_DOUBLE_EQ(m.output(), 4.8);
  m.setGoal(4.61);  // 0.39 mm back
  m.step(0.001);
  EXPECT_DOUBLE_EQ(m.output(), 4.8);
  // Beyond it, the fingertip follows half the dead band ahead of the horn.
  m.setGoal(4.3);
  m.step(0.001);
  EXPECT_NEAR(m.output(), 4.5, 1e-12);
  m.setGoal(3.0);
  m.step(0.001);
  EXPECT_NEAR(m.output(), 3.2, 1e-12);
  m.reset(1.0);
  EXPECT_DOUBLE_EQ(m.output(), 1.0);
}

TEST(ServoMotion, BadDrivesAreRefusedByName) {
  EXPECT_NE(validate(ServoDrive{-0.1, 0.0})->find("lag"), std::string::npos);
  EXPECT_NE(validate(ServoDrive{0.0, std::nan("")})->find("backlash"), std::string::npos);
  EXPECT_THROW(ServoMotion(ServoProfile{}, 0.0, ServoDrive{0.0, -1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace ballcloth::device
