#include "model/spin_accumulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "model/evaluation.h"
#include "model/rolling.h"

namespace ballcloth::model {
namespace {

// The accumulator against evaluateSpin on the whole series, after every sample: the same figures
// to the bit, over however many whole cycles the samples so far cover.
void expectSameAsTheWholeSeries(const OrientationSeries& series, double periodS) {
  SpinAccumulator acc(periodS);
  OrientationSeries prefix;
  for (std::size_t i = 0; i < series.tS.size(); ++i) {
    ASSERT_TRUE(acc.add(series.tS[i], series.Q[i]));
    prefix.tS.push_back(series.tS[i]);
    prefix.Q.push_back(series.Q[i]);
    const double span = prefix.tS.back() - prefix.tS.front();
    const int cycles = static_cast<int>(std::floor((span + kSampleTimeSlackS) / periodS));
    ASSERT_EQ(acc.wholeCycles(), cycles) << "sample " << i;
    if (cycles < 1) continue;
    const SpinEvaluation whole = evaluateSpin(prefix, 1.0 / periodS, cycles, prefix.tS.front());
    const SpinEvaluation streamed = acc.evaluate();
    SCOPED_TRACE(testing::Message() << "sample " << i << " t " << prefix.tS.back());
    ASSERT_EQ(streamed.accumulatedAngleRad, whole.accumulatedAngleRad);
    ASSERT_EQ(streamed.accumulatedAxis, whole.accumulatedAxis);
    ASSERT_EQ(streamed.meanSpinRateRadPerS, whole.meanSpinRateRadPerS);
    ASSERT_EQ(streamed.maxCycleAngleRad, whole.maxCycleAngleRad);
    ASSERT_EQ(streamed.netAngleRad, whole.netAngleRad);
    ASSERT_EQ(streamed.netAxis, whole.netAxis);
  }
  EXPECT_EQ(acc.samples(), static_cast<long>(series.tS.size()));
  EXPECT_EQ(acc.firstTS(), series.tS.front());
  EXPECT_EQ(acc.lastTS(), series.tS.back());
}

// Rolling round a circle (docs/model.md section 6) at 200 Hz: cycle boundaries fall on samples.
TEST(SpinAccumulator, EqualsEvaluateSpinOnRegularSamples) {
  for (double t0 : {0.0, 0.013}) {
    SCOPED_TRACE(t0);
    OrientationSeries s;
    for (int i = 0; i <= 1700; ++i) {
      s.tS.push_back(t0 + i / 200.0);
      s.Q.push_back(circleRollingOrientation(30.0, 6.0, 0.5, s.tS.back()));
    }
    expectSameAsTheWholeSeries(s, 2.0);
  }
}

// Jittered sample times with repeated ones and a random walk of the orientation (a noisy gyro):
// boundaries fall between samples and the per-cycle axes differ.
TEST(SpinAccumulator, EqualsEvaluateSpinOnIrregularSamples) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  OrientationSeries s;
  double t = 0.37;
  Eigen::Quaterniond Q(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, -2, 0.5).normalized()));
  for (int i = 0; i < 3000; ++i) {
    s.tS.push_back(t);
    s.Q.push_back(Q);
    if (i % 97 != 0) t += 0.002 + 0.006 * u(rng);  // now and then the same time twice
    const Eigen::Vector3d omega(0.3 * (u(rng) - 0.5), 0.3 * (u(rng) - 0.5), 0.8 + 0.2 * u(rng));
    Q = stepWithBaseOmega(Q, omega, 0.005);
  }
  expectSameAsTheWholeSeries(s, 0.7);
}

TEST(SpinAccumulator, LessThanOneCycleHasNoSpinYet) {
  SpinAccumulator acc(2.0);
  EXPECT_EQ(acc.wholeCycles(), 0);
  EXPECT_THROW(acc.evaluate(), std::logic_error);
  const Eigen::Quaterniond turned(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  ASSERT_TRUE(acc.add(1.0, Eigen::Quaterniond::Identity()));
  ASSERT_TRUE(acc.add(2.5, turned));
  EXPECT_EQ(acc.wholeCycles(), 0);
  EXPECT_THROW(acc.evaluate(), std::logic_error);
  EXPECT_EQ(acc.firstQ().coeffs(), Eigen::Quaterniond::Identity().coeffs());
  EXPECT_EQ(acc.lastQ().coeffs(), turned.coeffs());
}

TEST(SpinAccumulator, RefusesBadInput) {
  EXPECT_THROW(SpinAccumulator(0.0), std::invalid_argument);
  EXPECT_THROW(SpinAccumulator(-1.0), std::invalid_argument);
  EXPECT_THROW(SpinAccumulator(std::nan("")), std::invalid_argument);
  SpinAccumulator acc(1.0);
  ASSERT_TRUE(acc.add(5.0, Eigen::Quaterniond::Identity()));
  EXPECT_FALSE(acc.add(4.0, Eigen::Quaterniond::Identity())) << "back in time";
  EXPECT_FALSE(acc.add(std::nan(""), Eigen::Quaterniond::Identity()));
  EXPECT_FALSE(acc.add(6.0, Eigen::Quaterniond(std::nan(""), 0, 0, 0)));
  EXPECT_EQ(acc.samples(), 1);
  EXPECT_EQ(acc.lastTS(), 5.0);
}

}  // namespace
}  // namespace ballcloth::model
