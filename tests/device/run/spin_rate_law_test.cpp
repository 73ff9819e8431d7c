#include "device/run/spin_rate_law.h"

#include <gtest/gtest.h>

#include <cmath>

#include "model/spin_plan.h"

namespace ballcloth::device {
namespace {

CircleLimits idealLimits() {
  CircleLimits l;
  l.R = 30.0;
  l.k = 1.0;
  l.B = model::idealB();
  l.f0Hz = 0.5;
  l.fMaxHz = 1.5;
  return l;
}

TEST(SpinRateLaw, CircleAndTurnsAreInverse) {
  for (double C : {0.0, 2.0, 10.0, 25.0}) {
    EXPECT_NEAR(circleForSpinTurns(spinTurnsOfCircle(C, 30.0), 30.0), C, 1e-9);
  }
}

// The initial command is the model's circle of section 6.2.
TEST(SpinRateLaw, StartsFromTheModelsCircle) {
  const SpinRateLaw law(10.0, idealLimits());
  const SpinRateDecision d = law.initial();
  EXPECT_NEAR(d.command.fHz, 0.5, 1e-12);
  EXPECT_NEAR(spinTurnsOfCircle(d.command.CMm, 30.0), 10.0 / (360.0 * 0.5), 1e-9);
  EXPECT_FALSE(d.saturated);
}

// Synthetic cycles from a plant with efficiency 0.6: the estimate converges on it and the command
// makes the target rotation.
TEST(SpinRateLaw, ConvergesOnASyntheticPlant) {
  SpinRateLaw law(10.0, idealLimits());
  CircleCommand c = law.initial().command;
  for (int i = 0; i < 12; ++i) {
    const double w = spinTurnsOfCircle(c.CMm, 30.0);
    const double rotation = 0.6 * 360.0 * w;
    c = law.update(rotation, w, c).command;
  }
  EXPECT_NEAR(law.efficiency(), 0.6, 1e-6);
  EXPECT_NEAR(0.6 * 360.0 * spinTurnsOfCircle(c.CMm, 30.0) * c.fHz, 10.0, 1e-3);
}

// C moves at most kMaxStepMm per update however wrong the measurement.
TEST(SpinRateLaw, StepsAreBounded) {
  SpinRateLaw law(10.0, idealLimits());
  const CircleCommand c = law.initial().command;
  const SpinRateDecision d = law.update(0.01, spinTurnsOfCircle(c.CMm, 30.0), c);
  EXPECT_LE(std::abs(d.command.CMm - c.CMm), SpinRateLaw::kMaxStepMm + 1e-9);
  EXPECT_GE(law.efficiency(), 0.05);
}

// Past the travel at f0 it raises f; past it at every f up to f max it holds the feasible circle
// that spins most and says so.
TEST(SpinRateLaw, RaisesFThenSaturates) {
  CircleLimits l = idealLimits();
  SpinRateLaw law(10.0, l);
  CircleCommand c = law.initial().command;
  SpinRateDecision d;
  for (int i = 0; i < 20; ++i) {
    const double w = spinTurnsOfCircle(c.CMm, 30.0);
    d = law.update(0.2 * 360.0 * w, w, c);
    c = d.command;
  }
  EXPECT_GT(c.fHz, 0.5);
  EXPECT_LE(law.amplitudeMm(c.CMm), l.zLimitMm);
  EXPECT_LE(2.0 * M_PI * c.fHz * law.amplitudeMm(c.CMm), l.maxSpeedMmPerS);
  l.fMaxHz = 0.6;
  SpinRateLaw capped(10.0, l);
  c = capped.initial().command;
  for (int i = 0; i < 20; ++i) {
    const double w = spinTurnsOfCircle(c.CMm, 30.0);
    d = capped.update(0.2 * 360.0 * w, w, c);
    c = d.command;
  }
  EXPECT_TRUE(d.saturated);
  EXPECT_LE(c.fHz, 0.6 + 1e-12);
  EXPECT_NEAR(c.CMm, capped.maxCircleMm(c.fHz), 1e-9);
  EXPECT_NE(d.message.find("saturated"), std::string::npos) << d.message;
}

TEST(SpinRateLaw, RefusesBadInputNamingIt) {
  EXPECT_THROW(SpinRateLaw(-1.0, idealLimits()), std::invalid_argument);
  CircleLimits l = idealLimits();
  l.fMaxHz = 0.2;
  EXPECT_THROW(SpinRateLaw(10.0, l), std::invalid_argument);
}

}  // namespace
}  // namespace ballcloth::device
