#include "app/gui/bench_profile_binding.h"

#include <gtest/gtest.h>

#include <QTemporaryDir>

namespace ballcloth::gui {
namespace {

device::BenchProfile profile() {
  device::BenchProfile p;
  p.servo = device::ProfilePort{"/dev/ttyUSB3", "FT6Z3ABC", 1000000};
  device::ProfileImu imu;
  imu.port = device::ProfilePort{"/dev/rfcomm0", "", 115200};
  imu.correction.gyroBiasDps = {0.5, -0.3, 0.2};
  imu.correction.mountRollDeg = 3.0;
  p.imu = imu;
  device::dxl::FingertipCalibration c;
  c.fingers[0].zeroTicks = 2100;
  p.calibration = c;
  model::Params g;
  g.a = 78.0;
  p.geometry = g;
  return p;
}

TEST(BenchProfileBinding, TheProfilesPortsAndBaudsReplaceThePanelsAndTheKindStays) {
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("bench.json"));
  ASSERT_EQ(device::saveBenchProfile(path.toStdString(), profile()), "");
  widgets::ConnectionChoice base;
  base.kind = device::HandKind::kSimulated;
  base.serial.servoPort = "/dev/ttyUSB9";
  base.serial.imuPort = "/dev/ttyUSB8";
  // The adapter with the profile's serial number is now at ttyUSB0: it is found there.
  device::PortInfo adapter;
  adapter.path = "/dev/ttyUSB0";
  adapter.serialNumber = "FT6Z3ABC";
  const ProfileOpen open = openBenchProfile(path, base, {adapter});
  ASSERT_TRUE(open.opened) << open.error.toStdString();
  const OpenedProfile& o = *open.opened;
  EXPECT_EQ(o.path, path);
  EXPECT_EQ(o.choice.kind, device::HandKind::kSimulated);
  EXPECT_EQ(o.choice.serial.servoPort, "/dev/ttyUSB0");
  EXPECT_EQ(o.choice.serial.servoBaud, 1000000);
  EXPECT_EQ(o.choice.serial.imuPort, "/dev/rfcomm0");
  EXPECT_EQ(o.choice.serial.imuBaud, 115200);
  EXPECT_EQ(o.hand.calibration.fingers[0].zeroTicks, 2100);
  EXPECT_DOUBLE_EQ(o.hand.imuCorrection.mountRollDeg, 3.0);
  EXPECT_DOUBLE_EQ(o.hand.params.a, 78.0);
}

TEST(BenchProfileBinding, ADamagedProfileIsRefusedNamingTheFileAndKeepsNothing) {
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("bench.json"));
  nlohmann::json j = device::toJson(profile());
  j["servo"]["baud"] = "fast";
  {
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(QByteArray::fromStdString(j.dump()));
  }
  const ProfileOpen open = openBenchProfile(path, {}, {});
  EXPECT_FALSE(open.opened);
  EXPECT_TRUE(open.error.contains(path)) << open.error.toStdString();
  EXPECT_TRUE(open.error.contains(QStringLiteral("baud"))) << open.error.toStdString();
}

}  // namespace
}  // namespace ballcloth::gui
