// The IMU page against ballcloth-sim's IMU served in-process on its pty (tests/support/
// bench_thread.h): finding it, setting the rate, the bias and the tilt the simulator was given (a
// calibrated model, not data) coming back into the shared context, and the refusals: a ball moved
// through the servo bus while measuring, an IMU that goes away, no port.
#include "widgets/setup/imu_setup_page.h"

#include <gtest/gtest.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QTest>
#include <thread>

#include "model/orientation.h"
#include "tests/support/bench_thread.h"

namespace ballcloth::widgets {
namespace {

bool waitIdle(ImuSetupPage& page) {
  return QTest::qWaitFor([&] { return !page.busy(); }, 15000);
}

TEST(ImuSetupPage, FindsTheImuSetsTheRateAndMeasuresBiasAndTilt) {
  device::BenchOptions options;
  options.imu.gyroBiasDps = {0.5, -0.3, 0.2};
  options.imu.gyroNoiseDps = 0.05;
  options.imuMountingTiltDeg = {3.0, -2.0};
  testing::BenchThread bench("page-imu", options);
  ASSERT_TRUE(bench.ok()) << bench.error();
  BenchSetupContext context;
  context.imuPort = bench.imuLink();
  ImuSetupPage page(context);
  page.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&page));

  page.detectButton()->click();
  ASSERT_TRUE(waitIdle(page));
  EXPECT_EQ(context.imuBaud, 115200) << page.statusText().toStdString();
  EXPECT_EQ(context.imuRateHz, 50.0);
  EXPECT_TRUE(page.infoText().startsWith(QStringLiteral("115200 baud")))
      << page.infoText().toStdString();

  page.rateBox()->setCurrentIndex(page.rateBox()->findData(100));
  page.setRateButton()->click();
  ASSERT_TRUE(waitIdle(page));
  EXPECT_EQ(context.imuRateHz, 100.0) << page.statusText().toStdString();

  page.secondsBox()->setValue(1.0);
  page.biasButton()->click();
  EXPECT_TRUE(page.busy());
  EXPECT_FALSE(page.levelButton()->isEnabled()) << "one step at a time";
  ASSERT_TRUE(waitIdle(page));
  // The tilt turns the bias into the sensor's frame: Rx(3)^T Ry(-2)^T (0.5, -0.3, 0.2), axis by
  // axis within the gyro's step (2000/32768 deg/s) and the noise's mean over the rest.
  const Eigen::Vector3d inSensor =
      model::quaternionFromRollPitchYaw(Eigen::Vector3d(3.0, -2.0, 0.0) * (M_PI / 180.0))
          .conjugate() *
      options.imu.gyroBiasDps;
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_NEAR(context.gyroBiasDps[axis], inSensor[axis], 0.05)
        << axis << " " << page.statusText().toStdString();
  }
  EXPECT_TRUE(page.biasText().startsWith(QStringLiteral("bias (")))
      << page.biasText().toStdString();

  page.levelButton()->click();
  ASSERT_TRUE(waitIdle(page));
  EXPECT_NEAR(context.mountingOffsetDeg.x(), 3.0, 0.05) << page.statusText().toStdString();
  EXPECT_NEAR(context.mountingOffsetDeg.y(), -2.0, 0.05);
}

TEST(ImuSetupPage, RefusesTheBiasWhenAFingertipMovesTheBall) {
  testing::BenchThread bench("page-imu-moved");
  ASSERT_TRUE(bench.ok()) << bench.error();
  BenchSetupContext context;
  context.imuPort = bench.imuLink();
  context.imuBaud = 115200;
  context.gyroBiasDps = {0.1, 0.1, 0.1};
  ImuSetupPage page(context);
  page.secondsBox()->setValue(2.0);
  const testing::LaterFingertipMove move(bench.servoLink(), std::chrono::milliseconds(500), {4.0, 0.0});
  ASSERT_EQ(move.error(), "");
  page.biasButton()->click();
  ASSERT_TRUE(waitIdle(page));
  EXPECT_TRUE(page.statusText().startsWith(QStringLiteral("Refused: the ball moved")))
      << page.statusText().toStdString();
  EXPECT_EQ(context.gyroBiasDps, Eigen::Vector3d(0.1, 0.1, 0.1)) << "the old bias stays";
}

TEST(ImuSetupPage, RefusesTheBiasWhenTheImuGoesAway) {
  testing::BenchThread bench("page-imu-gone");
  ASSERT_TRUE(bench.ok()) << bench.error();
  BenchSetupContext context;
  context.imuPort = bench.imuLink();
  context.imuBaud = 115200;
  ImuSetupPage page(context);
  page.secondsBox()->setValue(2.0);
  page.biasButton()->click();
  std::thread unplug([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    bench.stop();
  });
  ASSERT_TRUE(waitIdle(page));
  unplug.join();
  EXPECT_TRUE(page.statusText().startsWith(QStringLiteral("Refused: the IMU stopped sending")))
      << page.statusText().toStdString();
}

TEST(ImuSetupPage, AsksForThePortFirst) {
  BenchSetupContext context;
  ImuSetupPage page(context);
  page.detectButton()->click();
  EXPECT_FALSE(page.busy());
  EXPECT_EQ(page.statusText(), QStringLiteral("Choose the IMU's port first."));
}

}  // namespace
}  // namespace ballcloth::widgets
