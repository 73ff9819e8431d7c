// The IMU correction against the emulator's own mounting model: a sensor tilted in the ball by
// (roll, pitch) reports mount^-1 times the ball's readings plus its bias, so correcting with the
// same tilt and bias must give the ball's readings back; the raw readings stay in the sample.
#include "device/recording/imu_correction.h"

#include <gtest/gtest.h>

#include <cmath>

#include "model/orientation.h"

namespace ballcloth::device {
namespace {

TEST(ImuCorrection, TurnsATiltedBiasedSensorBackIntoTheBallsFrame) {
  ImuCorrection c;
  c.gyroBiasDps = {0.5, -0.3, 0.2};
  c.mountRollDeg = 3.0;
  c.mountPitchDeg = -2.0;
  const Eigen::Vector3d ballGyro(10.0, -4.0, 25.0);
  const Eigen::Vector3d ballAcc(0.0, 0.0, 1.0);
  const Eigen::Quaterniond mount =
      model::quaternionFromRollPitchYaw(Eigen::Vector3d(3.0, -2.0, 0.0) * (M_PI / 180.0));
  Sample s;
  s.gyroDps = mount.conjugate() * ballGyro + c.gyroBiasDps;
  s.accG = mount.conjugate() * ballAcc;
  const Sample raw = s;
  applyImuCorrection(c, s);
  EXPECT_NEAR((s.gyroDps - ballGyro).norm(), 0.0, 1e-12);
  EXPECT_NEAR((s.accG - ballAcc).norm(), 0.0, 1e-12);
  EXPECT_TRUE(s.hasRawImu);
  EXPECT_EQ(s.gyroRawDps, raw.gyroDps);
  EXPECT_EQ(s.accRawG, raw.accG);
}

// An identified bias measured on corrected readings, folded into the correction: the folded one
// corrects the raw readings to exactly what correcting and then taking the bias off gives, axis by
// axis, with and without a mounting tilt.
TEST(ImuCorrection, AFurtherBallFrameBiasFoldsIntoTheCorrection) {
  const Eigen::Vector3d ballBias(0.12, -0.4, 0.35);
  for (double tilt : {0.0, 4.0}) {
    SCOPED_TRACE(tilt);
    ImuCorrection c;
    c.gyroBiasDps = {0.5, -0.3, 0.2};
    c.mountRollDeg = tilt;
    c.mountPitchDeg = -tilt / 2.0;
    Sample s;
    s.gyroDps = {10.0, -4.0, 25.0};
    s.accG = {0.02, -0.01, 0.99};
    Sample corrected = s;
    applyImuCorrection(c, corrected);
    Sample folded = s;
    applyImuCorrection(withBallFrameGyroBias(c, ballBias), folded);
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_NEAR(folded.gyroDps[axis], corrected.gyroDps[axis] - ballBias[axis], 1e-12) << axis;
      EXPECT_NEAR(folded.accG[axis], corrected.accG[axis], 1e-15) << axis;
    }
    EXPECT_EQ(folded.gyroRawDps, s.gyroDps);
  }
}

TEST(ImuCorrection, IdentityAndValidation) {
  EXPECT_TRUE(ImuCorrection{}.isIdentity());
  ImuCorrection c;
  c.mountPitchDeg = 91.0;
  EXPECT_FALSE(c.isIdentity());
  ASSERT_TRUE(validate(c));
  EXPECT_NE(validate(c)->find("mount_pitch_deg"), std::string::npos);
  c = {};
  c.gyroBiasDps.y() = std::nan("");
  ASSERT_TRUE(validate(c));
  EXPECT_NE(validate(c)->find("gyro_bias_dps"), std::string::npos);
}

}  // namespace
}  // namespace ballcloth::device
