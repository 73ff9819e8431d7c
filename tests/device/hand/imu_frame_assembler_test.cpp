#include "device/hand/imu_frame_assembler.h"

#include <gtest/gtest.h>

namespace ballcloth::device {
namespace {

wit::Frame frame(std::uint8_t type, std::int16_t x) { return wit::Frame{type, {x, 0, 0, 2500}}; }

const wit::Frame kAcc = frame(wit::frame_type::kAcceleration, 2048);
const wit::Frame kGyro = frame(wit::frame_type::kAngularVelocity, 1638);
const wit::Frame kAngles = frame(wit::frame_type::kAngle, 182);

TEST(ImuFrameAssembler, ClosesASetOnTheAngleFrame) {
  ImuFrameAssembler a;
  EXPECT_FALSE(a.add(kAcc));
  EXPECT_FALSE(a.add(kGyro));
  const auto set = a.add(kAngles);
  ASSERT_TRUE(set);
  EXPECT_TRUE(set->hasAcc && set->hasGyro && set->hasAngles);
  EXPECT_NEAR(set->accG.x(), 1.0, 1e-12);           // 2048 / 32768 * 16 g
  EXPECT_NEAR(set->gyroDps.x(), 99.975586, 1e-5);   // 1638 / 32768 * 2000 deg/s
  EXPECT_NEAR(set->anglesDeg.x(), 0.99975586, 1e-7);  // 182 / 32768 * 180 deg
  EXPECT_EQ(a.incompleteSets(), 0u);
}

TEST(ImuFrameAssembler, ALostAngleFrameClosesTheSetAtTheNextAcceleration) {
  ImuFrameAssembler a;
  a.add(kAcc);
  a.add(kGyro);
  const auto set = a.add(kAcc);  // the 0x53 of this period was lost
  ASSERT_TRUE(set);
  EXPECT_FALSE(set->hasAngles);
  EXPECT_EQ(a.incompleteSets(), 1u);
  EXPECT_FALSE(a.add(kGyro));
  EXPECT_TRUE(a.add(kAngles));
}

TEST(ImuFrameAssembler, ASetWithoutGyroIsDroppedAndCounted) {
  ImuFrameAssembler a;
  a.add(kAcc);
  EXPECT_FALSE(a.add(kAngles));  // 0x52 lost
  EXPECT_EQ(a.droppedSets(), 1u);
  // A device configured for gyro only still yields one set per frame.
  ImuFrameAssembler gyroOnly;
  EXPECT_FALSE(gyroOnly.add(kGyro));
  EXPECT_TRUE(gyroOnly.add(kGyro));
  EXPECT_TRUE(gyroOnly.add(kGyro));
  EXPECT_FALSE(gyroOnly.add(frame(0x54, 1)));  // magnetometer: ignored
}

}  // namespace
}  // namespace ballcloth::device
