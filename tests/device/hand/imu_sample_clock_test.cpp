#include "device/hand/imu_sample_clock.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace ballcloth::device {
namespace {

constexpr double kPeriodS = 0.02;  // 50 Hz, ballcloth-sim's default output rate

// Feeds the clock sets sent every period from t = 0 with the given arrival delays; returns the
// dates.
std::vector<double> dateAll(ImuSampleClock& clock, const std::vector<double>& delaysS) {
  std::vector<double> dates;
  for (std::size_t k = 0; k < delaysS.size(); ++k) {
    dates.push_back(clock.date(static_cast<double>(k) * kPeriodS + delaysS[k]));
  }
  return dates;
}

TEST(ImuSampleClock, DatesTheFirstSetsOnArrival) {
  ImuSampleClock clock;
  EXPECT_DOUBLE_EQ(clock.date(1.0), 1.0);
  EXPECT_DOUBLE_EQ(clock.date(1.03), 1.03);
  EXPECT_EQ(clock.periodS(), 0.0);
}

// Arrival jitter of up to 8 ms (a USB adapter's latency timer, a busy reader) leaves the dates'
// spacing off the sensor's period by at most a quarter of what the arrivals' own spacing is off.
TEST(ImuSampleClock, SmoothsArrivalJitterToTheSensorsPeriod) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> delay(0.001, 0.009);
  std::vector<double> delays(500);
  for (double& d : delays) d = delay(rng);
  ImuSampleClock clock;
  const std::vector<double> dates = dateAll(clock, delays);
  double worstArrivalS = 0.0;
  double worstDateS = 0.0;
  for (std::size_t k = 60; k < dates.size(); ++k) {  // past the first second
    const double arrivalGapS = (delays[k] - delays[k - 1]);
    worstArrivalS = std::max(worstArrivalS, std::abs(arrivalGapS));
    worstDateS = std::max(worstDateS, std::abs(dates[k] - dates[k - 1] - kPeriodS));
    // Never after the arrival, and never before the set was sent.
    EXPECT_LE(dates[k], static_cast<double>(k) * kPeriodS + delays[k]);
    EXPECT_GE(dates[k], static_cast<double>(k) * kPeriodS);
  }
  std::printf("[figure] worst spacing error: arrivals %.2f ms, dates %.2f ms\n",
              worstArrivalS * 1e3, worstDateS * 1e3);
  EXPECT_GT(worstArrivalS, 0.006);
  EXPECT_LT(worstDateS, 0.25 * worstArrivalS);
}

// The reader stalls for 80 ms: the set due then arrives 60 ms late and the three after it at once.
// Each is dated about one period after the one before, so their gyro rates are integrated over
// their own periods, and the stall's four periods add up to four periods.
TEST(ImuSampleClock, DatesASetsHeldUpByAStallOnePeriodApart) {
  std::vector<double> delays(100, 0.002);
  const double burstS = 60 * kPeriodS + 0.062;  // when sets 60..63 reach the host
  for (int k = 60; k < 64; ++k) delays[k] = burstS - k * kPeriodS;
  ImuSampleClock clock;
  const std::vector<double> dates = dateAll(clock, delays);
  for (int k = 60; k < 64; ++k) {
    EXPECT_NEAR(dates[k] - dates[k - 1], kPeriodS, 0.004) << "set " << k;
    EXPECT_LE(dates[k], burstS);
  }
  EXPECT_NEAR(dates[63] - dates[59], 4 * kPeriodS, 0.004);
  // Back on time afterwards.
  EXPECT_NEAR(dates[99], 99 * kPeriodS + 0.002, 0.001);
}

// Sets that never came (a silence, frames lost on the line) are not delay: the next set is dated
// on arrival rather than one period after the last.
TEST(ImuSampleClock, ASilenceEndsOnArrival) {
  ImuSampleClock clock;
  for (int k = 0; k < 60; ++k) clock.date(k * kPeriodS + 0.002);
  const double back = 60 * kPeriodS + 0.5;
  EXPECT_DOUBLE_EQ(clock.date(back), back);
  EXPECT_NEAR(clock.date(back + kPeriodS), back + kPeriodS, 1e-12);
}

// Dates always increase, also for sets that arrive in the same read.
TEST(ImuSampleClock, DatesIncreaseForSetsThatArriveTogether) {
  ImuSampleClock clock;
  const double t = 1.0;
  double last = clock.date(t);
  for (int k = 0; k < 5; ++k) {
    const double d = clock.date(t);
    EXPECT_GE(d, last + ImuSampleClock::kMinSpacingS);
    last = d;
  }
  clock.reset();
  EXPECT_DOUBLE_EQ(clock.date(0.5), 0.5);
}

}  // namespace
}  // namespace ballcloth::device
