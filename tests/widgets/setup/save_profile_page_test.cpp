// The save page: what the set-up found is summarised and written as a bench profile that reads back
// the same, an existing profile's geometry and bench model are kept, and a damaged file there is
// not replaced until the operator saves again after being told.
#include "widgets/setup/save_profile_page.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <filesystem>
#include <fstream>

#include "device/hand/bench_profile.h"

namespace ballcloth::widgets {
namespace {

namespace fs = std::filesystem;

bool waitIdle(SaveProfilePage& page) {
  return QTest::qWaitFor([&] { return !page.busy(); }, 10000);
}

BenchSetupContext foundContext() {
  BenchSetupContext c;
  c.servoPort = "/dev/ttyUSB0";
  c.servoPortSerial = "FT6Z3ABC";
  c.imuPort = "/dev/rfcomm0";
  c.imuBaud = 115200;
  c.imuRateHz = 100;
  c.calibration.fingers[0].zeroTicks = 2110;
  c.calibration.fingers[1].sign = -1;
  c.gyroBiasDps = {0.5, -0.3, 0.2};
  c.mountingOffsetDeg = {3.0, -2.0, 0.0};
  return c;
}

fs::path freshDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("ballcloth-save-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(SaveProfilePage, SavesWhatTheSetUpFoundAndKeepsTheRestOfTheProfile) {
  const fs::path dir = freshDir("ok");
  const std::string file = (dir / "bench.json").string();
  device::BenchProfile before;
  model::Params g;
  g.a = 60.0;
  before.geometry = g;
  before.benchModel = {{"roll_efficiency", 0.9}};
  ASSERT_EQ(device::saveBenchProfile(file, before), "");

  BenchSetupContext context = foundContext();
  SaveProfilePage page(context, QString::fromStdString(file));
  EXPECT_TRUE(page.summaryText().contains(QStringLiteral("zero 2110 ticks, sign 1")));
  EXPECT_TRUE(
      page.summaryText().contains(QStringLiteral("Gyro bias: (0.500, -0.300, 0.200) deg/s")));
  EXPECT_FALSE(page.isComplete());
  QSignalSpy saved(&page, &SaveProfilePage::saved);
  page.saveButton()->click();
  ASSERT_TRUE(waitIdle(page));
  ASSERT_EQ(saved.count(), 1) << page.statusText().toStdString();
  EXPECT_TRUE(page.isComplete());

  const device::ProfileLoad back = device::loadBenchProfile(file);
  ASSERT_TRUE(back.profile) << back.error;
  EXPECT_EQ(back.profile->servo->usbSerial, "FT6Z3ABC");
  EXPECT_EQ(back.profile->imu->rateHz, 100);
  EXPECT_EQ(back.profile->imu->correction.gyroBiasDps, context.gyroBiasDps);
  EXPECT_EQ(back.profile->imu->correction.mountRollDeg, 3.0);
  EXPECT_EQ(back.profile->calibration->fingers[0].zeroTicks, 2110);
  EXPECT_EQ(back.profile->calibration->fingers[1].sign, -1);
  EXPECT_EQ(back.profile->geometry->a, 60.0) << "kept";
  EXPECT_EQ(back.profile->benchModel, before.benchModel) << "kept";
  fs::remove_all(dir);
}

TEST(SaveProfilePage, DoesNotReplaceADamagedFileUntilToldTwice) {
  const fs::path dir = freshDir("damaged");
  const std::string file = (dir / "bench.json").string();
  std::ofstream(file) << "{\"format\": \"ballcloth-bench-profile\", \"vers";
  BenchSetupContext context = foundContext();
  SaveProfilePage page(context, QString::fromStdString(file));
  page.saveButton()->click();
  ASSERT_TRUE(waitIdle(page));
  EXPECT_TRUE(
      page.statusText().startsWith(QStringLiteral("Not saved: the file there cannot be read")))
      << page.statusText().toStdString();
  EXPECT_FALSE(page.isComplete());
  EXPECT_FALSE(device::loadBenchProfile(file).profile) << "left alone";
  page.saveButton()->click();
  ASSERT_TRUE(waitIdle(page));
  EXPECT_TRUE(page.isComplete()) << page.statusText().toStdString();
  EXPECT_TRUE(device::loadBenchProfile(file).profile);
  fs::remove_all(dir);
}

TEST(SaveProfilePage, SaysWhenTheFolderIsNotThere) {
  BenchSetupContext context = foundContext();
  SaveProfilePage page(context, QStringLiteral("/nonexistent/folder/bench.json"));
  page.saveButton()->click();
  ASSERT_TRUE(waitIdle(page));
  EXPECT_TRUE(page.statusText().startsWith(QStringLiteral("Not saved: cannot write")))
      << page.statusText().toStdString();
  EXPECT_FALSE(page.isComplete());
}

}  // namespace
}  // namespace ballcloth::widgets
