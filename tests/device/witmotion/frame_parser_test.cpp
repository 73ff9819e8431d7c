#include "device/witmotion/frame_parser.h"

#include <gtest/gtest.h>

#include <random>

#include "device/witmotion/frame_encoder.h"
#include "tests/support/hex_support.h"

namespace ballcloth::device::wit {
namespace {

using test::concat;
using test::hex;

// The captured frames of docs/hardware.md; the expected values are given there to 3 decimals.
const test::Bytes kAcc = hex("55 51 AE FF 0C 00 12 08 78 08 F9");
const test::Bytes kGyro = hex("55 52 00 00 00 00 00 00 78 08 27");
const test::Bytes kAngle = hex("55 53 43 00 87 01 6D 01 6A 42 8D");
constexpr double kPrintedTolerance = 0.0005;

TEST(WitFrameParser, CapturedFramesOfHardwareMdScaleToTheirValues) {
  FrameParser parser;
  const auto frames = parser.feed(concat({kAcc, kGyro, kAngle}));
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0].type, frame_type::kAcceleration);
  EXPECT_NEAR(frames[0].vector().x(), -0.040, kPrintedTolerance);
  EXPECT_NEAR(frames[0].vector().y(), 0.006, kPrintedTolerance);
  EXPECT_NEAR(frames[0].vector().z(), 1.009, kPrintedTolerance);
  EXPECT_DOUBLE_EQ(frames[0].temperatureC(), 21.68);
  EXPECT_EQ(frames[1].type, frame_type::kAngularVelocity);
  EXPECT_EQ(frames[1].vector(), Eigen::Vector3d::Zero());
  EXPECT_EQ(frames[2].type, frame_type::kAngle);
  EXPECT_NEAR(frames[2].vector().x(), 0.368, kPrintedTolerance);
  EXPECT_NEAR(frames[2].vector().y(), 2.148, kPrintedTolerance);
  EXPECT_NEAR(frames[2].vector().z(), 2.005, kPrintedTolerance);
  EXPECT_EQ(parser.stats().frames, 3u);
  EXPECT_EQ(parser.stats().discardedBytes, 0u);
}

TEST(WitFrameParser, ScaleIsExactlyRawOver32768TimesFullScale) {
  FrameParser parser;
  const auto frames = parser.feed(encodeFrame(frame_type::kAngularVelocity, {-32768, 16384, 1, 0}));
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_DOUBLE_EQ(frames[0].vector().x(), -2000.0);
  EXPECT_DOUBLE_EQ(frames[0].vector().y(), 1000.0);
  EXPECT_DOUBLE_EQ(frames[0].vector().z(), 2000.0 / 32768.0);
}

TEST(WitFrameParser, ByteAtATimeAndEverySplitGiveTheSameFrames) {
  const test::Bytes stream = concat({kAcc, kGyro, kAngle});
  for (std::size_t cut = 0; cut <= stream.size(); ++cut) {
    FrameParser parser;
    auto frames = parser.feed(std::span(stream).first(cut));
    for (std::size_t i = cut; i < stream.size(); ++i) {
      const auto more = parser.feed(std::span(stream).subspan(i, 1));
      frames.insert(frames.end(), more.begin(), more.end());
    }
    ASSERT_EQ(frames.size(), 3u) << cut;
    EXPECT_EQ(frames[2].raw, (std::array<std::int16_t, 4>{67, 391, 365, 0x426A}));
  }
}

TEST(WitFrameParser, GarbageBeforeAndBetweenFramesIsSkipped) {
  FrameParser parser;
  // Garbage with false starts: 0x55 bytes whose sum fails.
  const test::Bytes g1 = hex("00 55 51 12");
  const test::Bytes g2 = hex("55 55 55");
  const auto frames = parser.feed(concat({g1, kAcc, g2, kGyro, kAngle}));
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0].type, frame_type::kAcceleration);
  EXPECT_EQ(frames[1].type, frame_type::kAngularVelocity);
  EXPECT_EQ(parser.stats().discardedBytes, g1.size() + g2.size());
  EXPECT_EQ(parser.stats().resyncs, 2u);
}

TEST(WitFrameParser, BadChecksumDropsOneByteAndResyncsOnTheNextFrame) {
  test::Bytes bad = kAcc;
  bad[4] ^= 0x10;
  FrameParser parser;
  const auto frames = parser.feed(concat({bad, kGyro}));
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].type, frame_type::kAngularVelocity);
  EXPECT_EQ(parser.stats().checksumErrors, 1u);
  EXPECT_EQ(parser.stats().discardedBytes, 11u);
  EXPECT_EQ(parser.stats().resyncs, 1u);
}

TEST(WitFrameParser, FrameStartingInsideABrokenFrameIsFound) {
  // A truncated frame (6 bytes) then a whole one: the parser must slide into the good frame.
  const test::Bytes truncated(kAcc.begin(), kAcc.begin() + 6);
  FrameParser parser;
  std::vector<Frame> frames;
  const test::Bytes stream = concat({truncated, kAngle, kGyro});
  for (std::uint8_t b : stream) parser.feed(std::span(&b, 1), frames);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].type, frame_type::kAngle);
  EXPECT_EQ(frames[1].type, frame_type::kAngularVelocity);
}

TEST(WitFrameParser, UnknownTypesPassThroughUnscaled) {
  FrameParser parser;
  const auto frames = parser.feed(encodeFrame(0x54, {1, 2, 3, 4}));  // magnetometer
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].type, 0x54);
  EXPECT_EQ(frames[0].raw[3], 4);
  EXPECT_EQ(frames[0].vector(), Eigen::Vector3d::Zero());
}

TEST(WitFrameParser, RandomNoiseBetweenRandomFramesLosesNoFrame) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> word(-32768, 32767);
  for (int trial = 0; trial < 200; ++trial) {
    test::Bytes stream;
    std::vector<std::array<std::int16_t, 4>> sent;
    for (int k = 0; k < 8; ++k) {
      // Noise without 0x55, so it cannot start a false frame that swallows a real one.
      for (int n = static_cast<int>(rng() % 5); n > 0; --n) {
        std::uint8_t b = static_cast<std::uint8_t>(rng());
        stream.push_back(b == 0x55 ? 0x54 : b);
      }
      std::array<std::int16_t, 4> raw{};
      for (auto& w : raw) w = static_cast<std::int16_t>(word(rng));
      sent.push_back(raw);
      const FrameBytes f = encodeFrame(frame_type::kAngularVelocity, raw);
      stream.insert(stream.end(), f.begin(), f.end());
    }
    FrameParser parser;
    std::vector<Frame> frames;
    for (std::size_t i = 0; i < stream.size();) {
      const std::size_t n = std::min<std::size_t>(1 + rng() % 20, stream.size() - i);
      parser.feed(std::span(stream).subspan(i, n), frames);
      i += n;
    }
    ASSERT_EQ(frames.size(), sent.size()) << trial;
    for (std::size_t i = 0; i < sent.size(); ++i) EXPECT_EQ(frames[i].raw, sent[i]);
  }
}

}  // namespace
}  // namespace ballcloth::device::wit
