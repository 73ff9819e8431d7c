#include "device/run/gyro_noise_meter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace ballcloth::device {
namespace {

double quantised(double v) { return std::round(v / kGyroResolutionDps) * kGyroResolutionDps; }

// A rolling ball's gyro as the IMU reports it: rates of tens of deg/s turning at the contact
// point's frequency on every axis, white noise sigma, rounded to the sensor's resolution.
void feedRolling(GyroNoiseMeter& meter, double sigmaDps, double fHz, double rateHz, int samples,
                 std::uint64_t seed = 3) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, sigmaDps);
  for (int i = 0; i < samples; ++i) {
    const double t = i / rateHz;
    const double th = 2.0 * std::numbers::pi * fHz * t;
    const Eigen::Vector3d motion(60.0 * std::cos(th), -60.0 * std::sin(th), 5.0 * std::sin(2 * th));
    Eigen::Vector3d g;
    for (int a = 0; a < 3; ++a) g[a] = quantised(motion[a] + (sigmaDps > 0 ? normal(rng) : 0.0));
    meter.add(t, g);
  }
}

TEST(GyroNoiseMeter, MeasuresTheWhiteNoiseUnderTheBallsMotion) {
  for (double sigma : {0.05, 0.3, 1.0}) {
    SCOPED_TRACE(sigma);
    GyroNoiseMeter meter;
    feedRolling(meter, sigma, 0.5, 50.0, 1500);
    const GyroNoise n = meter.noise();
    ASSERT_TRUE(n.known());
    // The reading holds the rounding too: sqrt(sigma^2 + q^2 / 12).
    const double expected = std::sqrt(sigma * sigma + kGyroResolutionDps * kGyroResolutionDps / 12);
    EXPECT_NEAR(n.sigmaDps / expected, 1.0, 0.08);
    EXPECT_NEAR(n.sampleIntervalS, 0.02, 1e-12);
  }
}

// With no noise at all the rounding is what is left: at most about q / sqrt(12), less where the
// ball's rates change slowly and neighbouring readings round alike. That is why the band counts
// q^2 / 12 itself: even a perfect gyro's floor is not zero.
TEST(GyroNoiseMeter, AQuietGyroReadsItsRounding) {
  GyroNoiseMeter meter;
  feedRolling(meter, 0.0, 0.5, 50.0, 1500);
  const GyroNoise n = meter.noise();
  ASSERT_TRUE(n.known());
  const double rounding = kGyroResolutionDps / std::sqrt(12.0);
  EXPECT_GT(n.sigmaDps, 0.4 * rounding);
  EXPECT_LT(n.sigmaDps, 1.05 * rounding);
  EXPECT_NEAR(GyroNoise({0.0, 0.02}).rotationSigmaDeg(2.0), rounding * std::sqrt(2.0 * 0.02),
              1e-15);
}

// Dropped readings (every 37th missing) start the difference chain again instead of reading the
// gap's jump as noise; the interval stays the nominal one.
TEST(GyroNoiseMeter, GapsDoNotReadAsNoise) {
  GyroNoiseMeter meter;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal(0.0, 0.3);
  for (int i = 0; i < 2000; ++i) {
    if (i % 37 == 36) continue;
    const double t = i * 0.02;
    const double th = 2.0 * std::numbers::pi * 0.5 * t;
    meter.add(t, Eigen::Vector3d(60.0 * std::cos(th) + normal(rng),
                                 60.0 * std::sin(th) + normal(rng), normal(rng)));
  }
  const GyroNoise n = meter.noise();
  EXPECT_NEAR(n.sigmaDps / 0.3, 1.0, 0.08);
  EXPECT_NEAR(n.sampleIntervalS, 0.02, 1e-12);
}

TEST(GyroNoiseMeter, NotKnownBeforeEnoughReadings) {
  GyroNoiseMeter meter;
  EXPECT_FALSE(meter.noise().known());
  feedRolling(meter, 0.3, 0.5, 50.0, GyroNoiseMeter::kMinDifferences + 2);
  EXPECT_FALSE(meter.noise().known());
  meter.add(1e3, Eigen::Vector3d::Zero());
  meter.add(1e3, Eigen::Vector3d::Zero());  // not forward in time: ignored
  EXPECT_FALSE(meter.noise().known());
  EXPECT_EQ(GyroNoise{}.rotationSigmaDeg(2.0), 0.0);
}

// The rotation a cycle integrates from the noise, against the same integration done by brute
// force: white noise sigma (plus the rounding) held over each sample period dt, summed over T.
TEST(GyroNoise, RotationSigmaMatchesTheIntegratedNoise) {
  const GyroNoise n{0.3, 0.02};
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal(0.0, 0.3);
  std::uniform_real_distribution<double> rounding(-kGyroResolutionDps / 2, kGyroResolutionDps / 2);
  for (double T : {0.5, 2.0, 10.0}) {
    SCOPED_TRACE(T);
    const int steps = static_cast<int>(std::lround(T / n.sampleIntervalS));
    const int trials = 4000;
    double sumSquares = 0.0;
    for (int k = 0; k < trials; ++k) {
      double rotation = 0.0;
      for (int i = 0; i < steps; ++i) rotation += (normal(rng) + rounding(rng)) * n.sampleIntervalS;
      sumSquares += rotation * rotation;
    }
    EXPECT_NEAR(std::sqrt(sumSquares / trials) / n.rotationSigmaDeg(T), 1.0, 0.04);
  }
}

}  // namespace
}  // namespace ballcloth::device
