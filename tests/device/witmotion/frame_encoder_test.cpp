#include "device/witmotion/frame_encoder.h"

#include <gtest/gtest.h>

#include "device/witmotion/frame_parser.h"
#include "tests/support/hex_support.h"

namespace ballcloth::device::wit {
namespace {

using test::toHex;

TEST(WitFrameEncoder, ReproducesTheCapturedFramesOfHardwareMd) {
  const double g = 16.0 / 32768.0;
  EXPECT_EQ(toHex(encodeAcceleration(Eigen::Vector3d(-82 * g, 12 * g, 2066 * g), 21.68)),
            "55 51 AE FF 0C 00 12 08 78 08 F9");
  EXPECT_EQ(toHex(encodeAngularVelocity(Eigen::Vector3d::Zero(), 21.68)),
            "55 52 00 00 00 00 00 00 78 08 27");
  const double d = 180.0 / 32768.0;
  EXPECT_EQ(toHex(encodeAngles(Eigen::Vector3d(67 * d, 391 * d, 365 * d), 0x426A)),
            "55 53 43 00 87 01 6D 01 6A 42 8D");
}

TEST(WitFrameEncoder, RoundTripThroughTheParserIsWithinHalfAnLsb) {
  FrameParser parser;
  const Eigen::Vector3d gyro(123.456, -987.65, 0.01);
  const auto frames = parser.feed(encodeAngularVelocity(gyro));
  ASSERT_EQ(frames.size(), 1u);
  const double lsb = 2000.0 / 32768.0;
  EXPECT_LE((frames[0].vector() - gyro).cwiseAbs().maxCoeff(), 0.5 * lsb + 1e-12);
  EXPECT_DOUBLE_EQ(frames[0].temperatureC(), 25.0);
}

TEST(WitFrameEncoder, SaturatesBeyondFullScaleLikeTheSensor) {
  EXPECT_EQ(toRaw(5000.0, 2000.0), 32767);
  EXPECT_EQ(toRaw(-5000.0, 2000.0), -32768);
  EXPECT_EQ(toRaw(std::nan(""), 2000.0), 0);
  EXPECT_EQ(toRaw(-2000.0, 2000.0), -32768);
}

}  // namespace
}  // namespace ballcloth::device::wit
