#include "device/simulation/imu_resolution.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "device/witmotion/frame.h"
#include "device/witmotion/frame_encoder.h"

namespace ballcloth::device {
namespace {

TEST(ImuResolution, TheSimulatedSensorHasTheWitMotionsFullScales) {
  EXPECT_EQ(kSimulatedAccFullScaleG, wit::kAccelerationFullScaleG);
  EXPECT_EQ(kSimulatedGyroFullScaleDps, wit::kAngularVelocityFullScaleDps);
  EXPECT_EQ(kSimulatedAngleFullScaleDeg, wit::kAngleFullScaleDeg);
}

// What the simulated IMU reads is exactly what the WitMotion's frame would carry: rounded to the
// step, saturated at the int16 range, NaN as 0.
TEST(ImuResolution, ReadingsAreWhatTheFrameCarries) {
  const double step = kSimulatedGyroFullScaleDps / 32768.0;
  const double values[] = {
      0.0,     0.4 * step, 0.6 * step, -0.6 * step, 1.2345,
      -987.65, 1999.99,    2500.0,     -2500.0,     std::numeric_limits<double>::quiet_NaN()};
  for (const double v : values) {
    const Eigen::Vector3d carried =
        asImuCarries(Eigen::Vector3d(v, -v, 0.5 * v), kSimulatedGyroFullScaleDps);
    const Eigen::Vector3d framed(wit::toRaw(v, wit::kAngularVelocityFullScaleDps) * step,
                                 wit::toRaw(-v, wit::kAngularVelocityFullScaleDps) * step,
                                 wit::toRaw(0.5 * v, wit::kAngularVelocityFullScaleDps) * step);
    EXPECT_EQ(carried, framed) << v;
  }
  EXPECT_EQ(asImuCarries(Eigen::Vector3d(0.6 * step, 0, 0), kSimulatedGyroFullScaleDps).x(), step);
  EXPECT_EQ(asImuCarries(Eigen::Vector3d(0.4 * step, 0, 0), kSimulatedGyroFullScaleDps).x(), 0.0);
}

}  // namespace
}  // namespace ballcloth::device
