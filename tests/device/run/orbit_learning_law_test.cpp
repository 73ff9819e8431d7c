#include "device/run/orbit_learning_law.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace ballcloth::device {
namespace {

constexpr int kBins = 64;
constexpr double kPeriodS = 2.0;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

PathLimits ellipseLimits(double amplitudeMm) {
  PathLimits l;
  l.reference.resize(kBins, 2);
  for (int j = 0; j < kBins; ++j) {
    const double th = kTwoPi * (j + 0.5) / kBins;
    l.reference.row(j) << amplitudeMm * std::cos(th), amplitudeMm * std::sin(th);
  }
  l.periodS = kPeriodS;
  return l;
}

LearningSettings settings(double gain, double limitMm = 5.0) {
  LearningSettings s;
  s.gain = gain;
  s.limitMm = limitMm;
  return s;
}

// A plant with memory, unlike the model the law assumes: the contact point follows the commanded
// path through a first-order lag (the servos) whose state runs on from cycle to cycle, with its
// own gain and a constant offset, plus what an estimate adds (noise). It is simulated in fine
// steps over the whole run, the command switching to the new correction at each cycle boundary,
// so the transient the switch leaves runs into the next cycle. truthError() is the plant's own
// error over the last cycle, measuredError() what an estimate with noise reads of it.
class LaggingPlant {
 public:
  static constexpr int kStepsPerBin = 8;

  LaggingPlant(const PathLimits& limits, double lagS, double gain, Eigen::RowVector2d offset,
               double noiseMm = 0.0)
      : reference_(limits.reference), lagS_(lagS), gain_(gain), offset_(offset), noiseMm_(noiseMm) {
    state_ = reference_.row(kBins - 1);
  }

  // Runs one cycle under correction c (on the bins) and returns the error on the bins as
  // measured.
  PathCorrection runCycle(const PathCorrection& c) {
    truth_.resize(kBins, 2);
    measured_.resize(kBins, 2);
    const double dt = kPeriodS / (kBins * kStepsPerBin);
    const double decay = std::exp(-dt / lagS_);
    for (int j = 0; j < kBins; ++j) {
      Eigen::RowVector2d sum = Eigen::RowVector2d::Zero();
      for (int i = 0; i < kStepsPerBin; ++i) {
        const double phase = (j + (i + 0.5) / kStepsPerBin) / kBins;
        const Eigen::RowVector2d command =
            (referenceAt(phase) + correctionAt(c, phase)).transpose();
        state_ = command + (state_ - command) * decay;
        sum += state_;
      }
      const Eigen::RowVector2d contact = gain_ * sum / kStepsPerBin + offset_;
      truth_.row(j) = reference_.row(j) - contact;
      measured_.row(j) =
          truth_.row(j) + noiseMm_ * Eigen::RowVector2d(normal_(rng_), normal_(rng_));
    }
    return measured_;
  }

  // Mean |Xcr - Xc| of the plant itself over the last cycle run.
  double truthError() const { return truth_.rowwise().norm().mean(); }

 private:
  Eigen::Vector2d referenceAt(double phase) const {
    // The reference between bins as the schedule reads the correction: the ellipse in closed
    // form.
    const double amplitude = reference_.row(0).norm();
    return {amplitude * std::cos(kTwoPi * phase), amplitude * std::sin(kTwoPi * phase)};
  }

  PathCorrection reference_;
  double lagS_;
  double gain_;
  Eigen::RowVector2d offset_;
  double noiseMm_;
  Eigen::RowVector2d state_;
  PathCorrection truth_;
  PathCorrection measured_;
  std::mt19937_64 rng_{7};
  std::normal_distribution<double> normal_{0.0, 1.0};
};

// Runs `cycles` cycles of the law on the plant; returns the plant's truth error after each.
std::vector<double> learn(OrbitLearningLaw& law, LaggingPlant& plant, int cycles,
                          PathCorrection* last = nullptr) {
  PathCorrection c = PathCorrection::Zero(kBins, 2);
  std::vector<double> errors;
  for (int k = 0; k < cycles; ++k) {
    const PathCorrection e = plant.runCycle(c);
    errors.push_back(plant.truthError());
    c = law.update(c, e).next;
  }
  if (last) *last = c;
  return errors;
}

// The plant lags twice as long as the law assumes and reaches 80 % of what it is sent, with an
// offset: the law, leading by the lag it assumes, drives the plant's own error far below where the
// open loop leaves it, and learns the offset (the mean) with it. What is left is Q's doing: it
// passes 98.9 % of the fundamental, so the law settles where (1 - Q) of the correction (about
// 4 mm here) balances the gain times the error, near 0.09 mm.
TEST(OrbitLearningLaw, ConvergesOnAPlantWhoseLagAndGainDifferFromTheAssumed) {
  LearningSettings s = settings(0.5);
  s.filterLagS = s.plant.lagS = 0.04;
  OrbitLearningLaw law(s, ellipseLimits(10.0));
  LaggingPlant plant(ellipseLimits(10.0), 0.08, 0.8, {0.3, -0.2});
  PathCorrection c;
  const std::vector<double> errors = learn(law, plant, 30, &c);
  std::printf("[figure] lag 0.08 s (assumed 0.04 s), gain 0.8: plant error %.3f -> %.4f mm\n",
              errors.front(), errors.back());
  EXPECT_GT(errors.front(), 2.0);  // the open loop: 20 % short, lagging, offset
  EXPECT_LT(errors.back(), 0.04 * errors.front());
  EXPECT_LT(std::abs(errors.back() - errors[errors.size() - 2]), 1e-3);  // settled
  // The offset is learned: the correction's mean undoes it (over the gain).
  const Eigen::RowVector2d mean = c.colwise().mean();
  EXPECT_LT((mean - Eigen::RowVector2d(-0.3, 0.2) / 0.8).norm(), 0.02) << mean;
  EXPECT_EQ(law.updates(), 30);
}

// Q without the mean (what the law does on the gyro's estimate, whose mean is no measurement):
// the correction stays zero-mean and the plant keeps its offset, while the rest is learned.
TEST(OrbitLearningLaw, WithoutTheMeanTheOffsetStays) {
  LearningSettings s = settings(0.5);
  s.learnMean = false;
  OrbitLearningLaw law(s, ellipseLimits(10.0));
  LaggingPlant plant(ellipseLimits(10.0), 0.04, 0.9, {0.3, -0.2});
  PathCorrection c;
  const std::vector<double> errors = learn(law, plant, 30, &c);
  EXPECT_LT(c.colwise().mean().norm(), 1e-12);
  const double offset = Eigen::Vector2d(0.3, -0.2).norm();
  EXPECT_NEAR(errors.back(), offset, 0.05 * offset);
  EXPECT_GT(errors.front(), 1.0);
}

// On a plant with a long lag the lead speeds the learning up: after 5 cycles the law that leads by
// the lag has taken the plant's error further down than the same law without a lead (per cycle
// the fundamental's error shrinks by |1 - L P| = 0.61 with the lead, 0.73 without).
TEST(OrbitLearningLaw, TheLeadSpeedsUpLearningOnALaggingPlant) {
  const double lagS = 0.25;
  LearningSettings plain = settings(0.5, 10.0);
  plain.plant.lagS = lagS;
  LearningSettings leading = plain;
  leading.filterLagS = lagS;
  OrbitLearningLaw withoutLead(plain, ellipseLimits(5.0));
  OrbitLearningLaw withLead(leading, ellipseLimits(5.0));
  EXPECT_DOUBLE_EQ(withLead.leadS(), lagS);
  LaggingPlant a(ellipseLimits(5.0), lagS, 1.0, {0, 0});
  LaggingPlant b(ellipseLimits(5.0), lagS, 1.0, {0, 0});
  const double without = learn(withoutLead, a, 6).back();
  const double with = learn(withLead, b, 6).back();
  std::printf("[figure] lag 0.25 s, 5 cycles: error %.4f mm without the lead, %.4f mm with it\n",
              without, with);
  EXPECT_LT(with, 0.6 * without);
}

// The input's advance (the identified lag compensation) is taken off the lead: what the law
// leads by is the lag the advance has not already taken up.
TEST(OrbitLearningLaw, TheInputsAdvanceIsTakenOffTheLead) {
  LearningSettings s = settings(0.5);
  s.filterLagS = 0.04;
  s.plant = {0.04, 0.035};
  EXPECT_NEAR(OrbitLearningLaw(s, ellipseLimits(5.0)).leadS(), 0.005, 1e-15);
}

// Measurement noise does not build up in the correction: on the lagging plant with 0.2 mm of
// noise on every bin of the estimate, the plant's own error after 50 cycles stays near what the
// noise-free learning reaches, and the correction holds no more than a fraction of the noise.
TEST(OrbitLearningLaw, NoiseDoesNotBuildUp) {
  LearningSettings s = settings(0.5);
  s.filterLagS = s.plant.lagS = 0.04;
  OrbitLearningLaw quiet(s, ellipseLimits(10.0));
  OrbitLearningLaw noisy(s, ellipseLimits(10.0));
  LaggingPlant clean(ellipseLimits(10.0), 0.06, 0.9, {0, 0});
  LaggingPlant withNoise(ellipseLimits(10.0), 0.06, 0.9, {0, 0}, 0.2);
  PathCorrection cQuiet;
  PathCorrection cNoisy;
  const double quietError = learn(quiet, clean, 50, &cQuiet).back();
  const std::vector<double> errors = learn(noisy, withNoise, 50, &cNoisy);
  std::printf("[figure] 0.2 mm noise: plant error %.3f -> %.4f mm (noise-free %.4f mm)\n",
              errors.front(), errors.back(), quietError);
  EXPECT_LT(errors.back(), quietError + 0.1);
  // What the noise put into the correction, bin by bin.
  const double noiseInCorrection =
      std::sqrt((cNoisy - cQuiet).rowwise().squaredNorm().mean() / 2.0);
  EXPECT_LT(noiseInCorrection, 0.5 * 0.2);
}

// The convergence check on the believed plant: a law whose filter leads by the lag the plant has
// passes with the asked gain; one that leads by far more than the plant lags is lowered to a gain
// that converges, and the check's verdict is what iterating the law on that plant does.
TEST(OrbitLearningLaw, TheConvergenceCheckPredictsWhatTheLawDoes) {
  LearningSettings matched = settings(0.5);
  matched.filterLagS = matched.plant.lagS = 0.04;
  const ConvergenceCheck ok = checkConvergence(matched, kBins, kPeriodS);
  EXPECT_TRUE(ok.ok);
  EXPECT_EQ(ok.gain, 0.5);
  EXPECT_TRUE(ok.message.empty()) << ok.message;
  EXPECT_LT(ok.bound, 1.0);
  EXPECT_GE(ok.bound, 0.5);  // the mean converges as 1 - gain

  // Leading by 0.3 s a plant that lags 0.02 s turns the 2nd harmonic's loop gain past 90 deg.
  LearningSettings wrong = settings(1.0);
  wrong.filterLagS = 0.3;
  wrong.plant.lagS = 0.02;
  EXPECT_GE(convergenceBound(wrong, 1.0, kBins, kPeriodS), 1.0);
  const ConvergenceCheck lowered = checkConvergence(wrong, kBins, kPeriodS);
  ASSERT_TRUE(lowered.ok) << lowered.message;
  EXPECT_LT(lowered.gain, 1.0);
  EXPECT_LT(lowered.bound, 1.0);
  EXPECT_NE(lowered.message.find("lowered"), std::string::npos) << lowered.message;

  // The plant the planner believes, with a path that holds the harmonic the check found wanting.
  PathLimits limits = ellipseLimits(10.0);
  const auto runOn = [&](double gain) {
    LearningSettings s = wrong;
    s.gain = gain;
    OrbitLearningLaw law(s, limits);
    LaggingPlant plant(limits, 0.02, 1.0, {0, 0});
    PathCorrection c = PathCorrection::Zero(kBins, 2);
    double largest = 0.0;
    for (int k = 0; k < 60; ++k) {
      PathCorrection e = plant.runCycle(c);
      for (int j = 0; j < kBins; ++j) e(j, 0) += 0.5 * std::cos(2.0 * kTwoPi * (j + 0.5) / kBins);
      c = law.update(c, e).next;
      largest = c.rowwise().norm().maxCoeff();
    }
    return largest;
  };
  // With the gain asked the correction runs up to its limit; with the gain the check chose it
  // settles well inside.
  EXPECT_GE(runOn(1.0), 5.0 - 1e-9);
  EXPECT_LT(runOn(lowered.gain), 2.0);
}

// A filter that leads by a whole cycle's worth of the wrong phase converges at no usable gain:
// the check refuses and says why.
TEST(OrbitLearningLaw, TheConvergenceCheckRefusesWhatNoUsableGainSaves) {
  LearningSettings s = settings(0.5);
  s.filterLagS = 0.5;  // a quarter of the period: the fundamental's loop gain turns 90 deg
  s.plant.lagS = 0.0;
  const ConvergenceCheck c = checkConvergence(s, kBins, kPeriodS);
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.message.find("would not converge"), std::string::npos) << c.message;
  EXPECT_NE(c.message.find("--learn-lag-s"), std::string::npos) << c.message;
}

// A correction that would push a finger past the travel is scaled back into it.
TEST(OrbitLearningLaw, KeepsTheInputWithinTheTravel) {
  PathLimits limits = ellipseLimits(17.0);
  OrbitLearningLaw law(settings(1.0, 20.0), limits);
  PathCorrection e = limits.reference;  // asks to double the orbit
  const LearningDecision d = law.update(PathCorrection::Zero(kBins, 2), e);
  EXPECT_TRUE(d.saturated);
  EXPECT_LT(d.scale, 1.0);
  EXPECT_TRUE(law.feasible(d.next));
  EXPECT_FALSE(law.feasible(d.next * 1.05));
  EXPECT_NE(d.message.find("travel"), std::string::npos) << d.message;
}

TEST(OrbitLearningLaw, TheCorrectionIsLimited) {
  OrbitLearningLaw law(settings(1.0, 0.5), ellipseLimits(5.0));
  PathCorrection e = PathCorrection::Constant(kBins, 2, 3.0);
  const LearningDecision d = law.update(PathCorrection::Zero(kBins, 2), e);
  EXPECT_NEAR(d.peakMm, 0.5, 1e-12);
  EXPECT_TRUE(d.saturated);
}

TEST(OrbitLearningLaw, RefusesBadSettings) {
  EXPECT_THROW(OrbitLearningLaw(settings(0.0), ellipseLimits(5.0)), std::invalid_argument);
  EXPECT_THROW(OrbitLearningLaw(settings(1.5), ellipseLimits(5.0)), std::invalid_argument);
  LearningSettings s = settings(0.5);
  s.filterLagS = -0.01;
  EXPECT_THROW(OrbitLearningLaw(s, ellipseLimits(5.0)), std::invalid_argument);
  s = settings(0.5);
  s.plant.lagS = std::nan("");
  EXPECT_THROW(OrbitLearningLaw(s, ellipseLimits(5.0)), std::invalid_argument);
}

}  // namespace
}  // namespace ballcloth::device
