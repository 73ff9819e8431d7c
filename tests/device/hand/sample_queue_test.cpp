#include "device/hand/sample_queue.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <thread>

namespace ballcloth::device {
namespace {

Sample at(double tS) {
  Sample s;
  s.tS = tS;
  return s;
}

TEST(SampleQueue, HandsOutSamplesOldestFirstAndEmptiesItself) {
  SampleQueue q(8);
  for (int i = 0; i < 5; ++i) q.push(at(i));
  std::vector<Sample> out{at(-1.0)};
  EXPECT_EQ(q.takeAll(out), 5u);
  ASSERT_EQ(out.size(), 6u) << "appends to what the caller already has";
  for (int i = 0; i < 5; ++i) EXPECT_EQ(out[i + 1].tS, i);
  EXPECT_TRUE(q.empty());
  EXPECT_EQ(q.takeAll(out), 0u);
  EXPECT_EQ(q.dropped(), 0);
}

TEST(SampleQueue, FullQueueDropsTheOldestAndCountsIt) {
  SampleQueue q(3);
  for (int i = 0; i < 7; ++i) q.push(at(i));
  EXPECT_EQ(q.size(), 3u);
  EXPECT_EQ(q.dropped(), 4);
  std::vector<Sample> out;
  q.takeAll(out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out.front().tS, 4.0) << "the newest survive";
  EXPECT_EQ(out.back().tS, 6.0);
  EXPECT_EQ(q.dropped(), 4) << "draining does not forget the losses";
  q.clear();
  EXPECT_EQ(q.dropped(), 0);
}

TEST(SampleQueue, CapacityOneKeepsTheLatest) {
  SampleQueue q(1);
  q.push(at(1.0));
  q.push(at(2.0));
  std::vector<Sample> out;
  q.takeAll(out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].tS, 2.0);
  EXPECT_EQ(q.dropped(), 1);
}

TEST(SampleQueue, ZeroCapacityIsRefused) {
  EXPECT_THROW(SampleQueue{0}, std::invalid_argument);
}

// A producer and a consumer at once: every sample is either taken, in order, or counted dropped.
TEST(SampleQueue, ConcurrentProducerAndConsumerLoseNothingUncounted) {
  constexpr int kSamples = 20000;
  SampleQueue q(64);
  std::thread producer([&] {
    for (int i = 0; i < kSamples; ++i) q.push(at(i));
  });
  std::vector<Sample> taken;
  while (taken.empty() || taken.back().tS < kSamples - 1) {
    q.takeAll(taken);
    if (q.dropped() + static_cast<long>(taken.size()) == kSamples) break;
  }
  producer.join();
  q.takeAll(taken);
  EXPECT_EQ(static_cast<long>(taken.size()) + q.dropped(), kSamples);
  for (std::size_t i = 1; i < taken.size(); ++i) ASSERT_LT(taken[i - 1].tS, taken[i].tS) << i;
}

}  // namespace
}  // namespace ballcloth::device
