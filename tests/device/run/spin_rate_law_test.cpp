#include "device/run/spin_rate_law.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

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

// The paper bench's gyro: 0.3 deg/s of white noise at 50 Hz.
GyroNoise paperGyro() { return {0.3, 0.02}; }

// A plant that is not the law's model: a ball of another radius that rolls only rho of its contact
// path (so it sweeps rho^2 of the area) and keeps eta of the spin that rolling implies; its gyro
// adds a constant vertical bias and white noise to the rotation each cycle integrates. The truth
// is what the ball does, the reading what the law is given.
struct SyntheticPlant {
  double R = 33.0;
  double rho = 0.9;
  double eta = 0.55;
  double biasDps = 0.0;  // vertical gyro bias the law is not told about
  GyroNoise gyro = paperGyro();
  std::mt19937_64 rng{7};
  std::normal_distribution<double> normal{0.0, 1.0};

  double trueRotationDeg(const CircleCommand& c) const {
    return eta * 360.0 * spinTurnsOfCircle(rho * c.CMm, R);
  }
  double trueSpinDegPerS(const CircleCommand& c) const { return trueRotationDeg(c) * c.fHz; }
  double readRotationDeg(const CircleCommand& c) {
    const double T = 1.0 / c.fHz;
    return trueRotationDeg(c) + biasDps * T + gyro.rotationSigmaDeg(T) * normal(rng);
  }
};

// Runs the law on the plant for `cycles` cycles the way the schedule runs them: a change starts at
// the next cycle, which ramps from the old circle to the new one (its reading is the ramp's and
// the law is told so), and the cycle after it runs the new circle.
struct LawRun {
  CircleCommand command;
  std::vector<SpinRateDecision> decisions;
};

LawRun runOnPlant(SpinRateLaw& law, SyntheticPlant& plant, int cycles) {
  LawRun run;
  run.command = law.initial().command;
  bool ramp = false;
  CircleCommand previous = run.command;
  for (int i = 0; i < cycles; ++i) {
    SpinCycle c;
    c.index = i;
    c.durationS = 1.0 / run.command.fHz;
    c.steady = !ramp;
    c.meanTurns = spinTurnsOfCircle(run.command.CMm, 30.0);
    // A ramp's reading lies between the two circles' and says little: give it the old one's.
    c.rotationDeg = plant.readRotationDeg(ramp ? previous : run.command);
    const SpinRateDecision d = law.update(c, plant.gyro, run.command);
    run.decisions.push_back(d);
    ramp = d.command.CMm != run.command.CMm;
    previous = run.command;
    run.command = d.command;
  }
  return run;
}

// A plant whose spin the circle law cannot describe (a pivot at the contact adds a fixed spin per
// cycle): the law never says "on target" while the counted cycle it heard from is more than a
// tenth away from the target, and says it once one lands within.
TEST(SpinRateLaw, SaysOnTargetOnlyWhenTheCountedCycleIsThere) {
  SpinRateLaw law(3.0, idealLimits());
  CircleCommand command = law.initial().command;
  const auto cycleAt = [&](double rateDegPerS, long index) {
    SpinCycle c;
    c.index = index;
    c.durationS = 1.0 / command.fHz;
    c.meanTurns = spinTurnsOfCircle(command.CMm, 30.0);
    c.rotationDeg = rateDegPerS * c.durationS;
    return c;
  };
  const GyroNoise quiet{0.01, 0.02};
  const SpinRateDecision far = law.update(cycleAt(5.8, 0), quiet, command);
  EXPECT_EQ(far.lastCycle, SpinCycleUse::kCounted);
  EXPECT_EQ(far.message.find("on target"), std::string::npos) << far.message;
  EXPECT_NE(far.message.find("approaching the target"), std::string::npos) << far.message;
  EXPECT_NE(far.message.find("5.8 deg/s"), std::string::npos) << far.message;
  command = far.command;
  const SpinRateDecision near = law.update(cycleAt(3.1, 1), quiet, command);
  EXPECT_EQ(near.message.rfind("on target: ", 0), 0U) << near.message;
}

TEST(SpinRateLaw, CircleAndTurnsAreInverse) {
  for (double C : {0.0, 2.0, 10.0, 25.0}) {
    EXPECT_NEAR(circleForSpinTurns(spinTurnsOfCircle(C, 30.0), 30.0), C, 1e-9);
  }
}

// The initial command is the model's circle of section 6.2, or the one an identified spin
// efficiency asks for.
TEST(SpinRateLaw, StartsFromTheModelsCircleOrTheIdentifiedEfficiency) {
  const SpinRateLaw law(10.0, idealLimits());
  const SpinRateDecision d = law.initial();
  EXPECT_NEAR(d.command.fHz, 0.5, 1e-12);
  EXPECT_NEAR(spinTurnsOfCircle(d.command.CMm, 30.0), 10.0 / (360.0 * 0.5), 1e-9);
  EXPECT_FALSE(d.saturated);
  CircleLimits l = idealLimits();
  l.initialEfficiency = 0.5;
  const SpinRateLaw seeded(10.0, l);
  EXPECT_NEAR(spinTurnsOfCircle(seeded.initial().command.CMm, 30.0), 10.0 / (360.0 * 0.5 * 0.5),
              1e-9);
  l.initialEfficiency = 0.0;
  EXPECT_THROW(SpinRateLaw(10.0, l), std::invalid_argument);
}

// On a plant with another ball, micro-slip, a spin efficiency of 0.55 and the paper's gyro noise,
// the law brings the plant's true spin to within 5 % of each target in 20 cycles; the ramps of its
// own changes never count.
TEST(SpinRateLaw, ReachesTheTargetOnAPlantThatIsNotItsModel) {
  for (double target : {1.0, 3.0, 10.0}) {
    SCOPED_TRACE(target);
    SpinRateLaw law(target, idealLimits());
    SyntheticPlant plant;
    const LawRun run = runOnPlant(law, plant, 20);
    EXPECT_NEAR(plant.trueSpinDegPerS(run.command) / target, 1.0, 0.05);
    int ramps = 0;
    for (const SpinRateDecision& d : run.decisions) {
      ramps += d.lastCycle == SpinCycleUse::kRamp;
      EXPECT_NE(d.lastCycle, SpinCycleUse::kNoise) << d.message;
      EXPECT_FALSE(d.belowNoiseFloor) << d.message;
    }
    EXPECT_GE(ramps, 1);
    EXPECT_EQ(law.updates() + law.skipped(), 20);
    EXPECT_EQ(law.skipped(), ramps);
  }
}

// A cycle whose rotation lies inside the noise band, or that turned the ball the wrong way beyond
// it, moves neither the efficiency nor C (the law used to clamp a negative reading to an
// efficiency of 0.05 and widen the circle by its full step).
TEST(SpinRateLaw, NoiseAndReversedCyclesNeverMoveC) {
  SpinRateLaw law(10.0, idealLimits());
  const CircleCommand c = law.initial().command;
  const GyroNoise gyro = paperGyro();
  const double band = SpinRateLaw::noiseBandDeg(gyro, 2.0);
  EXPECT_NEAR(band, 3.0 * std::sqrt((0.09 + kGyroResolutionDps * kGyroResolutionDps / 12.0) * 0.04),
              1e-12);
  SpinCycle cycle;
  cycle.durationS = 2.0;
  cycle.meanTurns = spinTurnsOfCircle(c.CMm, 30.0);
  for (double rotation : {0.9 * band, -0.9 * band, -3.0 * band, -20.0}) {
    SCOPED_TRACE(rotation);
    cycle.rotationDeg = rotation;
    const SpinRateDecision d = law.update(cycle, gyro, c);
    EXPECT_EQ(d.command.CMm, c.CMm);
    EXPECT_EQ(d.command.fHz, c.fHz);
    EXPECT_EQ(law.efficiency(), 1.0);
    EXPECT_EQ(law.updates(), 0);
    EXPECT_EQ(d.lastCycle, rotation < -band ? SpinCycleUse::kReversed : SpinCycleUse::kNoise);
    EXPECT_NE(d.message.find("does not count"), std::string::npos) << d.message;
  }
  // The same reading on a ramp does not count either, however clear of the noise.
  cycle.rotationDeg = 2.0;
  cycle.steady = false;
  EXPECT_EQ(law.update(cycle, gyro, c).command.CMm, c.CMm);
  EXPECT_EQ(law.updates(), 0);
  EXPECT_EQ(law.skipped(), 5);
  // Until the noise is measured nothing counts.
  cycle.steady = true;
  EXPECT_EQ(law.update(cycle, GyroNoise{}, c).lastCycle, SpinCycleUse::kNoise);
  EXPECT_EQ(law.updates(), 0);
}

// C steps by at most a factor kMaxStepRatio however wrong the reading, for a small circle as for
// a large one (the law used to allow 4 mm, three times a 1.4 mm circle).
TEST(SpinRateLaw, StepsAreRelativeToTheCircle) {
  for (double target : {0.2, 10.0}) {
    SCOPED_TRACE(target);
    SpinRateLaw law(target, idealLimits());
    const CircleCommand c = law.initial().command;
    SpinCycle cycle;
    cycle.durationS = 2.0;
    cycle.meanTurns = spinTurnsOfCircle(c.CMm, 30.0);
    // A tenth of the model's rotation, clear of a quiet gyro's noise band.
    const GyroNoise quiet{0.05, 0.02};
    cycle.rotationDeg = 0.1 * 360.0 * cycle.meanTurns;
    ASSERT_GT(cycle.rotationDeg, SpinRateLaw::noiseBandDeg(quiet, 2.0));
    const SpinRateDecision up = law.update(cycle, quiet, c);
    EXPECT_EQ(up.lastCycle, SpinCycleUse::kCounted) << up.message;
    EXPECT_GT(up.command.CMm, c.CMm);
    EXPECT_LE(up.command.CMm,
              std::max(SpinRateLaw::kMaxStepRatio * c.CMm, c.CMm + SpinRateLaw::kMinStepMm) + 1e-9);
    // And down: a reading of twice the model's, from the widened circle.
    SpinRateLaw other(target, idealLimits());
    cycle.rotationDeg = 2.0 * 360.0 * cycle.meanTurns;
    const SpinRateDecision down = other.update(cycle, quiet, c);
    EXPECT_LT(down.command.CMm, c.CMm);
    EXPECT_GE(down.command.CMm,
              std::min(c.CMm / SpinRateLaw::kMaxStepRatio, c.CMm - SpinRateLaw::kMinStepMm) - 1e-9);
  }
}

// A target whose rotation per cycle lies inside the noise band (0.06 deg/s at 0.5 Hz turns the
// ball 0.12 deg a cycle; the paper's gyro integrates to 3 sigma = 0.18 deg over 2 s at 50 Hz):
// the law holds its circle and says so, whatever the cycles read, and names the floor.
TEST(SpinRateLaw, BelowTheNoiseFloorItHoldsTheCircleAndSaysSo) {
  SpinRateLaw law(0.06, idealLimits());
  SyntheticPlant plant;
  const LawRun run = runOnPlant(law, plant, 20);
  EXPECT_EQ(run.command.CMm, law.initial().command.CMm);
  EXPECT_EQ(law.updates(), 0);
  const SpinRateDecision& last = run.decisions.back();
  EXPECT_TRUE(last.belowNoiseFloor);
  const double floor = SpinRateLaw::noiseBandDeg(plant.gyro, 2.0) * 0.5;
  EXPECT_NEAR(last.noiseFloorDegPerS, floor, 1e-12);
  EXPECT_GT(floor, 0.06);
  EXPECT_NE(last.message.find("below the noise floor"), std::string::npos) << last.message;
  // The plant's true spin stays below the target plus the floor it states (here: below the
  // target, as the open loop leaves it).
  EXPECT_LT(plant.trueSpinDegPerS(run.command), 0.06 + floor);
  // The same target on a quiet gyro (quantisation only) is resolved and reached.
  SpinRateLaw quiet(0.06, idealLimits());
  SyntheticPlant quietPlant;
  quietPlant.gyro.sigmaDps = 0.0;
  const LawRun resolved = runOnPlant(quiet, quietPlant, 20);
  EXPECT_FALSE(resolved.decisions.back().belowNoiseFloor);
  EXPECT_NEAR(quietPlant.trueSpinDegPerS(resolved.command) / 0.06, 1.0, 0.05);
}

// A vertical gyro bias the law is not told about reads as spin: the loop then brings the reading,
// not the ball, to the target, and the ball's true spin is off by the bias (which is why the
// identified bias is taken off the gyro; device/run/run_controller.h).
TEST(SpinRateLaw, AnUnknownBiasShiftsTheTrueSpinByTheBias) {
  SpinRateLaw law(3.0, idealLimits());
  SyntheticPlant plant;
  plant.biasDps = 0.3;
  const LawRun run = runOnPlant(law, plant, 20);
  EXPECT_NEAR(plant.trueSpinDegPerS(run.command), 3.0 - 0.3, 0.15);
}

// Past the travel at f0 it raises f; past it at every f up to f max it holds the feasible circle
// that spins most and says so. Judged on the plant: the raised f reaches the target, the capped one
// falls short within the travel and the speed limit.
TEST(SpinRateLaw, RaisesFThenSaturates) {
  CircleLimits l = idealLimits();
  SpinRateLaw law(10.0, l);
  SyntheticPlant plant;
  plant.eta = 0.4;
  const LawRun raised = runOnPlant(law, plant, 20);
  EXPECT_GT(raised.command.fHz, 0.5);
  EXPECT_LE(law.amplitudeMm(raised.command.CMm), l.zLimitMm);
  EXPECT_LE(2.0 * M_PI * raised.command.fHz * law.amplitudeMm(raised.command.CMm),
            l.maxSpeedMmPerS);
  EXPECT_FALSE(raised.decisions.back().saturated) << raised.decisions.back().message;
  EXPECT_NEAR(plant.trueSpinDegPerS(raised.command) / 10.0, 1.0, 0.05);
  l.fMaxHz = 0.6;
  SpinRateLaw capped(10.0, l);
  SyntheticPlant cappedPlant;
  cappedPlant.eta = 0.25;
  const LawRun held = runOnPlant(capped, cappedPlant, 20);
  const SpinRateDecision& d = held.decisions.back();
  EXPECT_TRUE(d.saturated);
  EXPECT_LE(held.command.fHz, 0.6 + 1e-12);
  EXPECT_NEAR(held.command.CMm, capped.maxCircleMm(held.command.fHz), 1e-9);
  EXPECT_LT(cappedPlant.trueSpinDegPerS(held.command), 10.0);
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
