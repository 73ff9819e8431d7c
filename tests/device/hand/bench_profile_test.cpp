// The bench profile file: a full round trip, a calibration file read as a profile (the older way
// to keep a bench) with its note, refusals that name the field (damaged, newer, wrong types,
// unknown keys), the ports found again by USB serial, and the hand options a profile fills in.
#include "device/hand/bench_profile.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace ballcloth::device {
namespace {

BenchProfile fullProfile() {
  BenchProfile p;
  p.servo = ProfilePort{"/dev/ttyUSB0", "FT6Z3ABC", 1000000};
  ProfileImu imu;
  imu.port = ProfilePort{"/dev/rfcomm0", "", 115200};
  imu.rateHz = 100;
  imu.correction.gyroBiasDps = {0.5, -0.3, 0.2};
  imu.correction.mountRollDeg = 3.0;
  imu.correction.mountPitchDeg = -2.0;
  imu.gyroStdDps = Eigen::Vector3d(0.05, 0.04, 0.06);
  p.imu = imu;
  dxl::FingertipCalibration c;
  c.fingers[0].zeroTicks = 2100;
  c.fingers[1].sign = -1;
  c.fingers[1].servoId = 7;
  p.calibration = c;
  model::Params g;
  g.a = 60.0;
  g.R = 25.0;
  p.geometry = g;
  p.benchModel = {{"roll_efficiency", 0.9}};
  return p;
}

std::string withField(const std::string& key, const nlohmann::json& value) {
  nlohmann::json j = toJson(fullProfile());
  j[key] = value;
  return j.dump();
}

TEST(BenchProfile, RoundTripsEverything) {
  const BenchProfile p = fullProfile();
  const ProfileLoad back = parseBenchProfile(toJsonText(p));
  ASSERT_TRUE(back.profile) << back.error;
  EXPECT_TRUE(back.note.empty());
  const BenchProfile& q = *back.profile;
  EXPECT_EQ(q.servo->path, "/dev/ttyUSB0");
  EXPECT_EQ(q.servo->usbSerial, "FT6Z3ABC");
  EXPECT_EQ(q.servo->baud, 1000000);
  EXPECT_EQ(q.imu->port.baud, 115200);
  EXPECT_EQ(q.imu->rateHz, 100);
  EXPECT_EQ(q.imu->correction, p.imu->correction);
  EXPECT_EQ(*q.imu->gyroStdDps, *p.imu->gyroStdDps);
  EXPECT_EQ(q.calibration->fingers[0].zeroTicks, 2100);
  EXPECT_EQ(q.calibration->fingers[1].sign, -1);
  EXPECT_EQ(q.calibration->fingers[1].servoId, 7);
  EXPECT_EQ(q.geometry->a, 60.0);
  EXPECT_EQ(q.geometry->A, 150.0);
  EXPECT_EQ(q.geometry->R, 25.0);
  EXPECT_EQ(q.benchModel, p.benchModel);
  EXPECT_EQ(toJsonText(q), toJsonText(p));
}

TEST(BenchProfile, AnEmptyProfileHasOnlyItsFormat) {
  const ProfileLoad back =
      parseBenchProfile(R"({"format": "ballcloth-bench-profile", "version": 1})");
  ASSERT_TRUE(back.profile) << back.error;
  EXPECT_FALSE(back.profile->servo);
  EXPECT_FALSE(back.profile->imu);
  EXPECT_FALSE(back.profile->calibration);
  EXPECT_TRUE(back.profile->benchModel.is_null());
}

TEST(BenchProfile, ReadsACalibrationFileAsAProfileWithOnlyTheCalibration) {
  dxl::FingertipCalibration c;
  c.fingers[1].zeroTicks = 1990;
  const ProfileLoad back = parseBenchProfile(dxl::toJson(c));
  ASSERT_TRUE(back.profile) << back.error;
  EXPECT_EQ(back.profile->calibration->fingers[1].zeroTicks, 1990);
  EXPECT_FALSE(back.profile->imu);
  EXPECT_NE(back.note.find("fingertip calibration file"), std::string::npos) << back.note;
}

TEST(BenchProfile, RefusesWhatItCannotReadAndNamesTheField) {
  const struct {
    std::string text;
    std::string says;
  } cases[] = {
      {R"({"format": "ballcloth-bench-profile", "version": 1, "imu": {"port": "/dev/rf)",
       "not valid JSON"},
      {R"({"format": "something-else", "version": 1})", "format: not a bench profile"},
      {R"({"format": "ballcloth-bench-profile", "version": 2})", "version: 2 is newer"},
      {R"({"format": "ballcloth-bench-profile"})", "version: expected"},
      {withField("imu", {{"gyro_bias_dps", {0.1, 0.2}}}), "imu.gyro_bias_dps: expected 3 numbers"},
      {withField("imu", {{"mount_roll_deg", 120}}), "imu.mount_roll_deg"},
      {withField("imu", {{"baud", "fast"}}), "imu.baud: expected a whole number"},
      {withField("servo", {{"port", 3}}), "servo.port: expected text"},
      {withField("servo", {{"speed", 3}}), "servo.speed: unknown field"},
      {withField("geometry", {{"R", -1}}), "geometry:"},
      {withField("bench_model", 5), "bench_model: expected an object or null"},
      {withField("calibration", {{"format", "ballcloth-fingertip-calibration"}, {"version", 1}}),
       "calibration: "},
      {withField("extra", 1), "extra: unknown field"},
  };
  for (const auto& c : cases) {
    const ProfileLoad r = parseBenchProfile(c.text);
    EXPECT_FALSE(r.profile) << c.text;
    EXPECT_NE(r.error.find(c.says), std::string::npos) << r.error << " / wanted: " << c.says;
  }
}

TEST(BenchProfile, SavesBesideAndLoadsWithTheFileNamed) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("ballcloth-profile-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "bench.json").string();
  ASSERT_EQ(saveBenchProfile(path, fullProfile()), "");
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  const ProfileLoad back = loadBenchProfile(path);
  ASSERT_TRUE(back.profile) << back.error;
  std::ofstream(path) << "{\"format\": \"ballcloth-bench-profile\", \"version\": 1, \"servo\": 4}";
  const ProfileLoad damaged = loadBenchProfile(path);
  EXPECT_FALSE(damaged.profile);
  EXPECT_NE(damaged.error.find(path), std::string::npos) << damaged.error;
  EXPECT_NE(damaged.error.find("servo: expected an object"), std::string::npos) << damaged.error;
  const ProfileLoad missing = loadBenchProfile((dir / "none.json").string());
  EXPECT_NE(missing.error.find("missing or not readable"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(BenchProfile, FindsThePortsAgainByUsbSerialAndFillsTheHandOptions) {
  PortInfo moved;
  moved.path = "/dev/ttyUSB3";
  moved.serialNumber = "FT6Z3ABC";
  moved.kind = PortKind::kUsb;
  HandOptions o;
  applyBenchProfile(fullProfile(), {moved}, true, o);
  EXPECT_EQ(o.kind, HandKind::kSerial);
  EXPECT_EQ(o.serial.servoPort, "/dev/ttyUSB3") << "found by its serial number";
  EXPECT_EQ(o.serial.imuPort, "/dev/rfcomm0") << "no serial number: the saved path";
  EXPECT_EQ(o.serial.servoBaud, 1000000);
  EXPECT_EQ(o.serial.imuBaud, 115200);
  EXPECT_EQ(o.calibration.fingers[0].zeroTicks, 2100);
  EXPECT_EQ(o.imuCorrection, fullProfile().imu->correction);
  EXPECT_EQ(o.params.a, 60.0);

  HandOptions given;
  given.serial.servoPort = "/dev/ttyACM0";
  given.params.a = 80.0;
  applyBenchProfile(fullProfile(), {moved}, false, given);
  EXPECT_EQ(given.serial.servoPort, "/dev/ttyACM0") << "the command line wins";
  EXPECT_EQ(given.params.a, 80.0);
}

}  // namespace
}  // namespace ballcloth::device
