#include "device/hand/rate_meter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace ballcloth::device {
namespace {

TEST(RateMeter, CountsTheEventsOfTheLastSecond) {
  RateMeter m;
  for (int i = 1; i <= 400; ++i) m.note(0.005 * i);  // 200 Hz for 2 s
  // Questions fall between two events, so no event sits on the window's edge.
  EXPECT_DOUBLE_EQ(m.rateHz(2.0025), 200.0);
  EXPECT_NEAR(m.intervalS(), 0.005, 1e-12);
  EXPECT_NEAR(m.lastS(), 2.0, 1e-12);
  EXPECT_NEAR(m.ageS(2.25), 0.25, 1e-12);
}

TEST(RateMeter, RateFallsWhenTheEventsStop) {
  RateMeter m;
  for (int i = 1; i <= 100; ++i) m.note(0.01 * i);  // 100 Hz until t = 1 s
  EXPECT_DOUBLE_EQ(m.rateHz(1.005), 100.0);
  EXPECT_DOUBLE_EQ(m.rateHz(1.505), 50.0) << "only (0.505, 1.505] counts";
  EXPECT_DOUBLE_EQ(m.rateHz(2.0), 0.0);
  EXPECT_NEAR(m.intervalS(), 0.01, 1e-12) << "the interval is of the last events seen";
}

TEST(RateMeter, IntervalIsKnownFromTheSecondEvent) {
  RateMeter m;
  EXPECT_EQ(m.intervalS(), 0.0);
  m.note(3.0);
  EXPECT_EQ(m.intervalS(), 0.0);
  m.note(3.1);
  EXPECT_NEAR(m.intervalS(), 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(m.rateHz(3.1), 2.0);
}

TEST(RateMeter, BeforeTheFirstEventTheAgeIsTheTimeSinceStart) {
  RateMeter m;
  EXPECT_LT(m.lastS(), 0.0);
  EXPECT_DOUBLE_EQ(m.ageS(0.7), 0.7);
  EXPECT_EQ(m.rateHz(0.7), 0.0);
  m.note(0.5);
  m.reset();
  EXPECT_DOUBLE_EQ(m.ageS(0.7), 0.7);
}

TEST(RateMeter, WindowSetsTheUnit) {
  RateMeter m(0.5);
  for (int i = 1; i <= 100; ++i) m.note(0.01 * i);
  EXPECT_DOUBLE_EQ(m.rateHz(1.005), 100.0) << "50 events in half a second";
}

TEST(RateMeter, BadWindowIsRefused) {
  EXPECT_THROW(RateMeter{0.0}, std::invalid_argument);
  EXPECT_THROW(RateMeter{std::nan("")}, std::invalid_argument);
}

}  // namespace
}  // namespace ballcloth::device
