#include "device/recording/session_manifest.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "device/recording/session_reader.h"
#include "tests/device/recording/session_rows_support.h"

namespace ballcloth::device {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(BALLCLOTH_SOURCE_DIR) / "tests/device/recording/data";

// Every field set to something other than its default, so that a field the JSON drops shows.
SessionManifest fullManifest() {
  SessionManifest m;
  m.programVersion = "9.8.7";
  m.startTime = "2026-12-15T05:00:00Z";
  m.endTime = "2026-12-15T05:01:00Z";
  SessionParameters p;
  p.params.a = 70.0;
  p.params.A = 140.0;
  p.params.R = 25.0;
  p.params.massKg = 0.2;
  p.params.gMPerS2 = 9.8;
  p.params.z3 = 1.5;
  p.map.k = 0.7243;
  p.map.B << 0.86, -0.87, 0.51, 0.49;
  p.durationS = 12.5;
  p.zLimitMm = 18.0;
  m.parameters = p;
  SessionPlan plan;
  plan.plan.kind = PlanKind::kOrbit;
  plan.plan.fHz = 0.25;
  plan.plan.orbit.type = model::OrbitType::kLissajous;
  plan.plan.orbit.param = 0.5;
  plan.plan.orbit.amplitudeMm = 7.5;
  plan.plan.orbit.fHz = 0.25;
  plan.plan.inverse = InverseKind::kExact;
  plan.plan.exactPoints = 128;
  plan.periodS = 8.0;
  plan.referenceAmplitudeMm = 7.5;
  m.plan = plan;
  SessionPorts ports;
  ports.kind = HandKind::kSerial;
  ports.description = "serial hand: servos on /dev/ttyUSB0, IMU on /dev/rfcomm0";
  ports.servoPort = "/dev/ttyUSB0";
  ports.imuPort = "/dev/rfcomm0";
  ports.servoBaud = 1000000;
  ports.imuBaud = 115200;
  m.ports = ports;
  dxl::FingertipCalibration c;
  c.fingers[0].zeroTicks = 2000;
  c.fingers[1].sign = -1;
  c.fingers[1].mmPerTick = 0.0151;
  m.calibration = c;
  m.columns = {"t_s", "z1_cmd_mm"};
  m.rows = 42;
  SessionSummary s;
  s.samples = 42;
  s.durationS = 0.82;
  s.trackingErrorMm = 0.31;
  s.meanSpinDegPerS = 9.75;
  s.netRotationDeg = 78.5;
  s.netAxis = {0.32, 0.01, 0.95};
  s.cycles = 4;
  s.spinRateFinalDegPerS = 9.9;
  s.trackingErrorFinalMm = 0.28;
  SessionController controller;
  controller.kind = "spin_rate";
  controller.CMm = 14.2;
  controller.fHz = 0.62;
  controller.efficiency = 0.55;
  controller.updates = 3;
  controller.saturated = true;
  controller.message = "saturated: holding the best feasible circle";
  controller.skipped = 2;
  controller.noiseFloorDegPerS = 0.09;
  controller.gyroNoiseDps = 0.3;
  controller.belowNoiseFloor = true;
  s.controller = controller;
  s.droppedFrames = 3;
  s.session = "sessions/20261215-050000";
  s.error = "recording: disk full";
  m.summary = s;
  return m;
}

SessionManifest roundTrip(const SessionManifest& m) {
  const ManifestRead read = parseManifest(toJson(m).dump(2));
  EXPECT_TRUE(read.manifest) << read.error;
  return read.manifest.value_or(SessionManifest{});
}

TEST(SessionManifest, RoundTripThroughJsonIsEqual) {
  const SessionManifest m = fullManifest();
  EXPECT_EQ(roundTrip(m), m);
  EXPECT_EQ(toJson(m)["schema_version"], kSessionSchemaVersion);
}

TEST(SessionManifest, RoundTripKeepsASimulatedHandAndAnEmptyManifest) {
  SessionManifest m = fullManifest();
  m.ports->kind = HandKind::kSimulated;
  m.ports->servoPort.clear();
  m.ports->imuPort.clear();
  m.ports->servoBaud = 0;
  m.ports->imuBaud = 0;
  BenchModel bench = *benchPreset("paper");
  bench.a = 78.0;
  bench.gyroBiasDps = {0.1, -0.2, 0.3};
  bench.imuRateHz = 100.0;
  bench.preset = "paper+overrides";
  m.ports->simulated = SimulatedHandRecord{0.0, 7, bench};
  m.calibration.reset();
  m.plan->plan = RunPlan{};
  EXPECT_EQ(roundTrip(m), m);
  EXPECT_EQ(roundTrip(SessionManifest{}), SessionManifest{});
}

TEST(SessionManifest, TheComparisonSeesEachPart) {
  // The round trips above are only as good as operator==: it must see a change anywhere.
  const SessionManifest base = fullManifest();
  SessionManifest m = base;
  m.parameters->map.B(1, 0) = 0.5;
  EXPECT_FALSE(m == base);
  m = base;
  m.plan->plan.exactPoints = 64;
  EXPECT_FALSE(m == base);
  m = base;
  m.ports->imuBaud = 9600;
  EXPECT_FALSE(m == base);
  m = base;
  m.calibration->fingers[1].zeroTicks = 1;
  EXPECT_FALSE(m == base);
  m = base;
  m.summary->netAxis.z() = 0.9;
  EXPECT_FALSE(m == base);
  m = base;
  m.summary->trackingErrorFinalMm = 0.3;
  EXPECT_FALSE(m == base);
  m = base;
  m.summary->controller->saturated = false;
  EXPECT_FALSE(m == base);
}

// The orbit learning's controller keeps its own fields through the round trip.
TEST(SessionManifest, RoundTripKeepsTheOrbitLearningController) {
  SessionManifest m = fullManifest();
  SessionController c;
  c.kind = "orbit_learning";
  c.fHz = 0.5;
  c.gain = 0.5;
  c.correctionMm = 0.8;
  c.updates = 19;
  c.message = "learning: largest correction 0.8 mm after 19 cycles";
  m.summary->controller = c;
  EXPECT_EQ(roundTrip(m), m);
  EXPECT_FALSE(toJson(m)["summary"]["controller"].contains("c_mm"));
  EXPECT_FALSE(toJson(m)["summary"]["controller"].contains("noise_floor_deg_s"));
}

// A session recorded by ballcloth-cli before the manifest: schema 1, the simulated hand's options
// flat in "ports" beside its description.
TEST(SessionManifest, ReadsACliSessionOfSchema1) {
  const RecordedSession s = readSession(kData / "schema1-cli-simulated");
  ASSERT_TRUE(s.ok) << s.error;
  const SessionManifest& m = s.manifest;
  EXPECT_EQ(m.schemaVersion, 1);
  EXPECT_EQ(m.programVersion, "0.1.0");
  EXPECT_EQ(m.endTime, "2026-12-14T21:04:17Z");
  ASSERT_TRUE(m.parameters && m.plan && m.ports && m.summary && m.rows);
  EXPECT_EQ(m.parameters->params.R, 30.0);
  EXPECT_EQ(m.parameters->map.k, 0.7243);
  EXPECT_EQ(m.parameters->map.B(0, 1), -0.8660254037844386);
  EXPECT_EQ(m.plan->plan.kind, PlanKind::kSpin);
  EXPECT_EQ(m.plan->plan.spinDegPerS, 30.0);
  EXPECT_EQ(m.plan->plan.fHz, 1.1);
  EXPECT_EQ(m.plan->periodS, 0.9090909090909091);
  EXPECT_EQ(m.ports->kind, HandKind::kSimulated);
  EXPECT_NE(m.ports->description.find("simulated hand"), std::string::npos);
  ASSERT_TRUE(m.ports->simulated);
  EXPECT_EQ(m.ports->simulated->timeScale, 0.0);
  EXPECT_EQ(m.ports->simulated->bench, BenchModel{});  // 50 Hz, efficiency 1, no noise
  EXPECT_EQ(m.ports->simulated->seed, 1u);
  EXPECT_FALSE(m.calibration);
  EXPECT_EQ(*m.rows, 3);
  EXPECT_EQ(m.summary->droppedFrames, 2);
  EXPECT_EQ(m.summary->session, "ballcloth-sessions/20261214-210417");
  EXPECT_EQ(m.summary->error, "");
  EXPECT_EQ(m.columns.size(), 20u);
  EXPECT_EQ(s.samples.rows.size(), 3u);
}

// A session the GUI recorded before the manifest on the serial hand and that was cut short: only
// the description in "ports", the calibration, no end time, rows or summary.
TEST(SessionManifest, ReadsAGuiSessionOfSchema1CutShort) {
  const fs::path dir = freshTestDir("schema1-gui");
  fs::create_directories(dir);
  fs::copy_file(kData / "schema1-gui/session.json", dir / "session.json");
  // The 18 columns without the model's Xc, and no rows.
  std::ofstream(dir / "samples.csv")
      << "t_s,z1_cmd_mm,z2_cmd_mm,z1_mm,z2_mm,gyro_x_dps,gyro_y_dps,gyro_z_dps,acc_x_g,acc_y_g,"
         "acc_z_g,roll_deg,pitch_deg,yaw_deg,Xcr_mm,Ycr_mm,Xce_mm,Yce_mm\n";
  const RecordedSession s = readSession(dir);
  ASSERT_TRUE(s.ok) << s.error;
  const SessionManifest& m = s.manifest;
  EXPECT_EQ(m.schemaVersion, 1);
  ASSERT_TRUE(m.ports && m.plan && m.calibration);
  EXPECT_EQ(m.ports->kind, HandKind::kSerial);
  EXPECT_EQ(m.ports->servoPort, "") << "schema 1 from the GUI did not record the ports";
  EXPECT_EQ(m.plan->plan.kind, PlanKind::kOrbit);
  EXPECT_EQ(m.plan->plan.orbit.type, model::OrbitType::kLissajous);
  EXPECT_EQ(m.plan->plan.inverse, InverseKind::kExact);
  EXPECT_EQ(m.plan->plan.exactPoints, 128);
  EXPECT_EQ(m.calibration->fingers[1].sign, -1);
  EXPECT_EQ(m.calibration->fingers[1].zeroTicks, 2050);
  EXPECT_FALSE(m.endTime);
  EXPECT_FALSE(m.rows);
  EXPECT_FALSE(m.summary);
  fs::remove_all(dir);
}

// Written as schema 2 and read back, a schema-1 session keeps everything it said.
TEST(SessionManifest, ASchema1SessionRewrittenAsSchema2SaysTheSame) {
  const ManifestRead old = parseManifest(slurp(kData / "schema1-gui/session.json"));
  ASSERT_TRUE(old.manifest) << old.error;
  SessionManifest again = roundTrip(*old.manifest);
  EXPECT_EQ(again.schemaVersion, kSessionSchemaVersion);
  again.schemaVersion = 1;
  EXPECT_EQ(again, *old.manifest);
}

std::string refusal(nlohmann::json j) {
  const ManifestRead r = manifestFromJson(j);
  EXPECT_FALSE(r.manifest) << j.dump();
  return r.error;
}

nlohmann::json validJson() { return toJson(fullManifest()); }

TEST(SessionManifest, TheImuCorrectionRoundTripsAndIsRefusedByName) {
  SessionManifest m = fullManifest();
  ImuCorrection c;
  c.gyroBiasDps = {0.5, -0.3, 0.2};
  c.mountPitchDeg = -2.0;
  m.imuCorrection = c;
  const ManifestRead back = manifestFromJson(toJson(m));
  ASSERT_TRUE(back.manifest) << back.error;
  EXPECT_EQ(*back.manifest->imuCorrection, c);
  EXPECT_FALSE(manifestFromJson(toJson(fullManifest())).manifest->imuCorrection)
      << "a session without a correction (as all of schema 1 and 2) reads as raw";
  nlohmann::json j = toJson(m);
  j["imu_correction"]["gyro_bias_dps"] = {1, 2};
  EXPECT_EQ(refusal(j).rfind("imu_correction.gyro_bias_dps:", 0), 0u) << refusal(j);
  j = toJson(m);
  j["imu_correction"]["mount_roll_deg"] = 200;
  EXPECT_EQ(refusal(j).rfind("imu_correction: mount_roll_deg", 0), 0u) << refusal(j);
}

TEST(SessionManifest, ANewerSchemaIsRefusedByName) {
  nlohmann::json j = validJson();
  j["schema_version"] = kSessionSchemaVersion + 1;
  const std::string e = refusal(j);
  EXPECT_NE(e.find("schema_version"), std::string::npos) << e;
  EXPECT_NE(e.find("newer"), std::string::npos) << e;
}

// A number no double holds is refused with a message, not thrown (the fuzzer found
// 1e20928955078125).
TEST(SessionManifest, ANumberBeyondADoubleIsRefused) {
  const ManifestRead read = parseManifest(R"({"format": "ballcloth-session", "x": 1e999})");
  EXPECT_FALSE(read.manifest.has_value());
  EXPECT_NE(read.error.find("out of range"), std::string::npos) << read.error;
}

TEST(SessionManifest, ADamagedFieldIsRefusedWithItsName) {
  const auto refusedAt = [](const std::string& field, nlohmann::json j) {
    const std::string e = refusal(std::move(j));
    EXPECT_EQ(e.rfind(field + ":", 0), 0u) << "want the field " << field << " first, got: " << e;
  };
  nlohmann::json j = validJson();
  j["plan"]["f_hz"] = "fast";
  refusedAt("plan.f_hz", j);
  j = validJson();
  j["parameters"].erase("R_mm");
  refusedAt("parameters.R_mm", j);
  j = validJson();
  j["parameters"]["B"][1] = {0.5};
  refusedAt("parameters.B", j);
  j = validJson();
  j["ports"]["kind"] = "telepathic";
  refusedAt("ports.kind", j);
  j = validJson();
  j["summary"]["samples"] = 1.5;
  refusedAt("summary.samples", j);
  j = validJson();
  j["summary"]["net_axis"] = {0, 1};
  refusedAt("summary.net_axis", j);
  j = validJson();
  j["summary"]["controller"] = {{"kind", "psychic"}};
  refusedAt("summary.controller.kind", j);
  j = validJson();
  j["summary"]["controller"] = {{"kind", "spin_rate"}, {"saturated", "yes"}};
  refusedAt("summary.controller.saturated", j);
  j = validJson();
  j["rows"] = -1;
  refusedAt("rows", j);
  j = validJson();
  j["calibration"]["fingers"][0]["sign"] = 3;
  refusedAt("calibration", j);
  j = validJson();
  j["format"] = "something-else";
  refusedAt("format", j);
  j = validJson();
  j["plan"]["kind"] = "dance";
  refusedAt("plan.kind", j);
}

TEST(SessionManifest, TextThatIsNotJsonIsRefused) {
  const ManifestRead r = parseManifest("{\"format\": \"ballcloth-session\", ");
  EXPECT_FALSE(r.manifest);
  EXPECT_NE(r.error.find("not valid JSON"), std::string::npos) << r.error;
  EXPECT_FALSE(parseManifest("[1, 2]").manifest);
}

TEST(SessionManifest, ReadSessionNamesTheFileAndTheField) {
  const fs::path dir = freshTestDir("manifest-refused");
  fs::create_directories(dir);
  nlohmann::json j = validJson();
  j["schema_version"] = 99;
  std::ofstream(dir / "session.json") << j.dump();
  std::ofstream(dir / "samples.csv") << "t_s\n";
  const RecordedSession s = readSession(dir);
  EXPECT_FALSE(s.ok);
  EXPECT_NE(s.error.find("session.json: schema_version: 99 is newer"), std::string::npos)
      << s.error;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ballcloth::device
