#include "device/recording/session_manifest.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace ballcloth::device {
namespace {

// A bad field, named by its dotted path from the top of session.json.
struct FieldError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string describeValue(const nlohmann::json& v) {
  std::string text = v.dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return text;
}

// Reads the fields of one JSON object; every error names the field's path.
class Fields {
 public:
  Fields(const nlohmann::json& j, std::string path) : j_(j), path_(std::move(path)) {
    if (!j_.is_object()) fail(path_, "expected an object, found " + describeValue(j_));
  }

  bool has(const char* key) const { return j_.contains(key) && !j_.at(key).is_null(); }
  std::string path(const char* key) const { return path_.empty() ? key : path_ + "." + key; }
  const nlohmann::json& raw(const char* key) const {
    if (!has(key)) fail(path(key), "missing");
    return j_.at(key);
  }
  Fields object(const char* key) const { return Fields(raw(key), path(key)); }
  std::string dump() const { return j_.dump(); }

  double number(const char* key) const {
    const nlohmann::json& v = raw(key);
    // JSON has no NaN or infinity; a number too large for a double reads as one, and would be
    // written back as null.
    if (!v.is_number() || !std::isfinite(v.get<double>())) {
      fail(path(key), "expected a finite number, found " + describeValue(v));
    }
    return v.get<double>();
  }
  double number(const char* key, double fallback) const {
    return has(key) ? number(key) : fallback;
  }
  long integer(const char* key) const {
    const nlohmann::json& v = raw(key);
    const bool fits = v.is_number_unsigned()
                          ? v.get<std::uint64_t>() <= std::numeric_limits<std::uint64_t>::max() / 2
                          : v.is_number_integer();
    if (!fits) fail(path(key), "expected a whole number, found " + describeValue(v));
    return v.get<long>();
  }
  long integer(const char* key, long fallback) const { return has(key) ? integer(key) : fallback; }
  std::string text(const char* key) const {
    const nlohmann::json& v = raw(key);
    if (!v.is_string()) fail(path(key), "expected a string, found " + describeValue(v));
    return v.get<std::string>();
  }
  std::string text(const char* key, const std::string& fallback) const {
    return has(key) ? text(key) : fallback;
  }
  bool boolean(const char* key, bool fallback) const {
    if (!has(key)) return fallback;
    const nlohmann::json& v = raw(key);
    if (!v.is_boolean()) fail(path(key), "expected true or false, found " + describeValue(v));
    return v.get<bool>();
  }
  std::vector<double> numbers(const char* key, std::size_t count) const {
    const nlohmann::json& v = raw(key);
    if (!v.is_array() || v.size() != count) {
      fail(path(key), "expected " + std::to_string(count) + " numbers, found " + describeValue(v));
    }
    std::vector<double> out;
    for (const auto& e : v) {
      if (!e.is_number() || !std::isfinite(e.get<double>())) {
        fail(path(key), "expected finite numbers, found " + describeValue(v));
      }
      out.push_back(e.get<double>());
    }
    return out;
  }

  [[noreturn]] static void fail(const std::string& path, const std::string& what) {
    throw FieldError((path.empty() ? std::string("session.json") : path) + ": " + what);
  }

 private:
  const nlohmann::json& j_;
  std::string path_;
};

std::optional<HandKind> handKindFromString(std::string_view s) {
  if (s == "serial") return HandKind::kSerial;
  if (s == "simulated") return HandKind::kSimulated;
  if (s == "replay") return HandKind::kReplay;
  return std::nullopt;
}

nlohmann::json toJson(const SessionParameters& p) {
  const Eigen::Matrix2d& B = p.map.B;
  return {{"a_mm", p.params.a},
          {"A_mm", p.params.A},
          {"R_mm", p.params.R},
          {"mass_kg", p.params.massKg},
          {"g_m_s2", p.params.gMPerS2},
          {"z3_mm", p.params.z3},
          {"k", p.map.k},
          {"B", {{B(0, 0), B(0, 1)}, {B(1, 0), B(1, 1)}}},
          {"duration_s", p.durationS},
          {"z_limit_mm", p.zLimitMm}};
}

SessionParameters parametersFrom(const Fields& f) {
  SessionParameters p;
  p.params.a = f.number("a_mm");
  p.params.A = f.number("A_mm");
  p.params.R = f.number("R_mm");
  p.params.massKg = f.number("mass_kg", p.params.massKg);
  p.params.gMPerS2 = f.number("g_m_s2", p.params.gMPerS2);
  p.params.z3 = f.number("z3_mm", p.params.z3);
  p.map.k = f.number("k");
  const nlohmann::json& B = f.raw("B");
  const auto isRow = [](const nlohmann::json& row) {
    return row.is_array() && row.size() == 2 && row[0].is_number() && row[1].is_number() &&
           std::isfinite(row[0].get<double>()) && std::isfinite(row[1].get<double>());
  };
  if (!B.is_array() || B.size() != 2 || !isRow(B[0]) || !isRow(B[1])) {
    Fields::fail(f.path("B"), "expected 2 rows of 2 finite numbers, found " + describeValue(B));
  }
  for (int r = 0; r < 2; ++r) {
    p.map.B(r, 0) = B[r][0].get<double>();
    p.map.B(r, 1) = B[r][1].get<double>();
  }
  p.durationS = f.number("duration_s");
  p.zLimitMm = f.number("z_limit_mm");
  return p;
}

nlohmann::json toJson(const SessionPlan& p) {
  nlohmann::json j = toJson(p.plan);
  j["period_s"] = p.periodS;
  j["reference_amplitude_mm"] = p.referenceAmplitudeMm;
  if (p.trackingEstimate) j["tracking_estimate"] = std::string(toString(*p.trackingEstimate));
  if (p.learnFrom) j["learn_from"] = std::string(toString(*p.learnFrom));
  return j;
}

// An optional estimate's name: absent or null is none, anything but a known name is refused.
std::optional<ContactEstimate> estimateFrom(const Fields& f, const char* key) {
  if (!f.has(key)) return std::nullopt;
  const std::string name = f.text(key);
  const std::optional<ContactEstimate> e = contactEstimateFromString(name);
  if (!e) {
    Fields::fail(f.path(key),
                 "expected \"fused\", \"gyro\" or \"kinematic\", found \"" + name + "\"");
  }
  return e;
}

SessionPlan planFrom(const Fields& f, const nlohmann::json& j) {
  SessionPlan p;
  try {
    p.plan = runPlanFromJson(j);
  } catch (const std::invalid_argument& e) {
    throw FieldError(e.what());  // runPlanFromJson names the field as plan.<key>
  }
  p.periodS = f.number("period_s");
  p.referenceAmplitudeMm = f.number("reference_amplitude_mm");
  p.trackingEstimate = estimateFrom(f, "tracking_estimate");
  p.learnFrom = estimateFrom(f, "learn_from");
  return p;
}

nlohmann::json toJson(const SessionPorts& p) {
  nlohmann::json j = {{"kind", std::string(toString(p.kind))}, {"description", p.description}};
  if (p.kind == HandKind::kSerial) {
    j["servo_port"] = p.servoPort;
    j["imu_port"] = p.imuPort;
    j["servo_baud"] = p.servoBaud;
    j["imu_baud"] = p.imuBaud;
  }
  if (p.simulated) {
    j["time_scale"] = p.simulated->timeScale;
    j["seed"] = p.simulated->seed;
    j["bench_model"] = toJson(p.simulated->bench);
  }
  if (p.kind == HandKind::kReplay) j["replay_dir"] = p.replayDir;
  return j;
}

// Schema 1 had no kind: the CLI wrote the serial ports or the simulation's options, the GUI only
// the hand's description, which starts with what the hand is.
HandKind kindOfSchema1(const Fields& f, const std::string& description) {
  if (f.has("servo_port") || description.rfind("serial hand", 0) == 0) return HandKind::kSerial;
  if (description.rfind("replay of", 0) == 0) return HandKind::kReplay;
  return HandKind::kSimulated;
}

SessionPorts portsFrom(const Fields& f, int schema) {
  SessionPorts p;
  if (schema == 1) {
    p.description = f.text("hand", "");
    p.kind = kindOfSchema1(f, p.description);
  } else {
    const std::string kind = f.text("kind");
    const auto k = handKindFromString(kind);
    if (!k) Fields::fail(f.path("kind"), "unknown hand kind \"" + kind + "\"");
    p.kind = *k;
    p.description = f.text("description", "");
  }
  p.servoPort = f.text("servo_port", "");
  p.imuPort = f.text("imu_port", "");
  p.servoBaud = static_cast<int>(f.integer("servo_baud", 0));
  p.imuBaud = static_cast<int>(f.integer("imu_baud", 0));
  p.replayDir = f.text("replay_dir", "");
  if (f.has("time_scale")) {
    SimulatedHandRecord s;
    s.timeScale = f.number("time_scale");
    if (schema >= 3) {
      try {
        s.bench = benchModelFromJson(f.raw("bench_model"), BenchModel{});
      } catch (const std::invalid_argument& e) {
        Fields::fail(f.path("bench_model"), e.what());
      }
    } else {
      // Before the bench model: the ideal bench, with the spin efficiency once called rolling
      // efficiency.
      BenchModel& b = s.bench;
      b.imuRateHz = f.number("imu_rate_hz", b.imuRateHz);
      b.spinEfficiency = f.number("rolling_efficiency", b.spinEfficiency);
      b.gyroNoiseDps = f.number("gyro_noise_dps", b.gyroNoiseDps);
      if (!(b == BenchModel{})) b.preset += "+overrides";
      if (auto e = validate(b)) Fields::fail(f.path("rolling_efficiency"), *e);
    }
    const long seed = f.integer("seed", static_cast<long>(s.seed));
    if (seed < 0) Fields::fail(f.path("seed"), "must not be negative");
    s.seed = static_cast<std::uint64_t>(seed);
    p.simulated = s;
  }
  return p;
}

SessionController controllerFrom(const Fields& f) {
  SessionController c;
  c.kind = f.text("kind");
  if (c.kind != "spin_rate" && c.kind != "orbit_learning") {
    Fields::fail(f.path("kind"),
                 "expected \"spin_rate\" or \"orbit_learning\", found \"" + c.kind + "\"");
  }
  c.CMm = f.number("c_mm", 0.0);
  c.fHz = f.number("f_hz", 0.0);
  c.efficiency = f.number("efficiency", 0.0);
  c.gain = f.number("gain", 0.0);
  c.correctionMm = f.number("correction_mm", 0.0);
  c.learnFrom = estimateFrom(f, "learn_from");
  c.leadS = f.number("lead_s", 0.0);
  c.convergence = f.number("convergence", 0.0);
  c.updates = static_cast<int>(f.integer("updates", 0));
  c.saturated = f.boolean("saturated", false);
  c.message = f.text("message", "");
  c.skipped = static_cast<int>(f.integer("skipped_cycles", 0));
  c.noiseFloorDegPerS = f.number("noise_floor_deg_s", 0.0);
  c.gyroNoiseDps = f.number("gyro_noise_dps", 0.0);
  c.belowNoiseFloor = f.boolean("below_noise_floor", false);
  return c;
}

SessionTruthSummary truthSummaryFrom(const Fields& f) {
  SessionTruthSummary t;
  t.trackingErrorMm = f.number("tracking_error_mm", 0.0);
  t.trackingErrorFinalMm = f.number("tracking_error_final_mm", 0.0);
  t.hasPose = f.has("net_rotation_deg");
  if (t.hasPose) {
    t.netRotationDeg = f.number("net_rotation_deg");
    const std::vector<double> a = f.numbers("net_axis", 3);
    t.netAxis = {a[0], a[1], a[2]};
    t.meanSpinDegPerS = f.number("mean_spin_deg_s", 0.0);
    t.spinRateFinalDegPerS = f.number("spin_rate_final_deg_s", 0.0);
  }
  return t;
}

SessionSummary summaryFrom(const Fields& f) {
  SessionSummary s;
  s.samples = f.integer("samples", 0);
  s.durationS = f.number("duration_s", 0.0);
  s.trackingErrorMm = f.number("tracking_error_mm", 0.0);
  s.meanSpinDegPerS = f.number("mean_spin_deg_s", 0.0);
  s.netRotationDeg = f.number("net_rotation_deg", 0.0);
  if (f.has("net_axis")) {
    const std::vector<double> a = f.numbers("net_axis", 3);
    s.netAxis = {a[0], a[1], a[2]};
  }
  s.cycles = static_cast<int>(f.integer("cycles", 0));
  s.spinRateFinalDegPerS = f.number("spin_rate_final_deg_s", 0.0);
  s.trackingErrorFinalMm = f.number("tracking_error_final_mm", 0.0);
  s.trackingEstimate = estimateFrom(f, "tracking_estimate");
  if (f.has("slip_indicator")) s.slipIndicator = f.number("slip_indicator");
  if (f.has("controller")) s.controller = controllerFrom(f.object("controller"));
  if (f.has("truth")) s.truth = truthSummaryFrom(f.object("truth"));
  s.droppedFrames = f.integer("dropped_frames", 0);
  s.session = f.text("session", "");
  s.error = f.text("error", "");
  s.torqueOffCause = f.text("torque_off_cause", "");
  return s;
}

ImuCorrection imuCorrectionFrom(const Fields& f) {
  ImuCorrection c;
  const std::vector<double> bias = f.numbers("gyro_bias_dps", 3);
  c.gyroBiasDps = {bias[0], bias[1], bias[2]};
  c.mountRollDeg = f.number("mount_roll_deg");
  c.mountPitchDeg = f.number("mount_pitch_deg");
  // validate() names the field first ("mount_roll_deg: ...").
  if (auto e = validate(c)) Fields::fail("imu_correction", *e);
  return c;
}

SessionManifest manifestFrom(const nlohmann::json& j) {
  const Fields f(j, "");
  SessionManifest m;
  if (f.has("format") && f.text("format") != kSessionFormat) {
    Fields::fail("format", "expected \"" + std::string(kSessionFormat) + "\", found " +
                               describeValue(j.at("format")));
  }
  m.schemaVersion = static_cast<int>(f.integer("schema_version", 1));
  if (m.schemaVersion < 1) {
    Fields::fail("schema_version", "must be 1 or more, found " + std::to_string(m.schemaVersion));
  }
  if (m.schemaVersion > kSessionSchemaVersion) {
    Fields::fail("schema_version",
                 std::to_string(m.schemaVersion) + " is newer than this program reads (up to " +
                     std::to_string(kSessionSchemaVersion) + "); use a newer ballcloth");
  }
  m.programVersion = f.text("program_version", "");
  m.startTime = f.text("start_time", "");
  if (f.has("end_time")) m.endTime = f.text("end_time");
  if (f.has("parameters")) m.parameters = parametersFrom(f.object("parameters"));
  if (f.has("plan")) m.plan = planFrom(f.object("plan"), j.at("plan"));
  if (f.has("ports")) m.ports = portsFrom(f.object("ports"), m.schemaVersion);
  if (f.has("calibration")) {
    const dxl::CalibrationLoad c = dxl::parseCalibrationJson(f.object("calibration").dump());
    if (!c.calibration) Fields::fail("calibration", c.error);
    m.calibration = c.calibration;
  }
  if (f.has("imu_correction")) m.imuCorrection = imuCorrectionFrom(f.object("imu_correction"));
  m.samplesFile = f.text("samples_file", m.samplesFile);
  if (f.has("columns")) {
    const nlohmann::json& columns = f.raw("columns");
    if (!columns.is_array()) Fields::fail("columns", "expected a list of column names");
    for (const auto& c : columns) {
      if (!c.is_string()) Fields::fail("columns", "expected names, found " + describeValue(c));
      m.columns.push_back(c.get<std::string>());
    }
  }
  if (f.has("rows")) {
    m.rows = f.integer("rows");
    if (*m.rows < 0) Fields::fail("rows", "must not be negative");
  }
  if (f.has("summary")) m.summary = summaryFrom(f.object("summary"));
  return m;
}

}  // namespace

std::string_view toString(HandKind k) {
  switch (k) {
    case HandKind::kSerial:
      return "serial";
    case HandKind::kReplay:
      return "replay";
    case HandKind::kSimulated:
      break;
  }
  return "simulated";
}

nlohmann::json toJson(const SessionController& c) {
  nlohmann::json j = {{"kind", c.kind}, {"f_hz", c.fHz}};
  if (c.kind == "spin_rate") {
    j["c_mm"] = c.CMm;
    j["efficiency"] = c.efficiency;
    j["skipped_cycles"] = c.skipped;
    j["noise_floor_deg_s"] = c.noiseFloorDegPerS;
    j["gyro_noise_dps"] = c.gyroNoiseDps;
    j["below_noise_floor"] = c.belowNoiseFloor;
  } else {
    j["gain"] = c.gain;
    j["correction_mm"] = c.correctionMm;
    if (c.learnFrom) j["learn_from"] = std::string(toString(*c.learnFrom));
    j["lead_s"] = c.leadS;
    j["convergence"] = c.convergence;
  }
  j["updates"] = c.updates;
  j["saturated"] = c.saturated;
  j["message"] = c.message;
  return j;
}

nlohmann::json toJson(const SessionTruthSummary& t) {
  nlohmann::json j = {{"simulation_only", true},
                      {"tracking_error_mm", t.trackingErrorMm},
                      {"tracking_error_final_mm", t.trackingErrorFinalMm}};
  if (t.hasPose) {
    j["net_rotation_deg"] = t.netRotationDeg;
    j["net_axis"] = {t.netAxis.x(), t.netAxis.y(), t.netAxis.z()};
    j["mean_spin_deg_s"] = t.meanSpinDegPerS;
    j["spin_rate_final_deg_s"] = t.spinRateFinalDegPerS;
  }
  return j;
}

nlohmann::json toJson(const SessionSummary& s) {
  nlohmann::json j = {{"samples", s.samples},
                      {"duration_s", s.durationS},
                      {"tracking_error_mm", s.trackingErrorMm},
                      {"mean_spin_deg_s", s.meanSpinDegPerS},
                      {"net_rotation_deg", s.netRotationDeg},
                      {"net_axis", {s.netAxis.x(), s.netAxis.y(), s.netAxis.z()}},
                      {"cycles", s.cycles},
                      {"spin_rate_final_deg_s", s.spinRateFinalDegPerS},
                      {"tracking_error_final_mm", s.trackingErrorFinalMm},
                      {"dropped_frames", s.droppedFrames},
                      {"session", s.session}};
  if (s.trackingEstimate) j["tracking_estimate"] = std::string(toString(*s.trackingEstimate));
  // null: no kinematic path to compare with (the key says the figure exists).
  j["slip_indicator"] = s.slipIndicator ? nlohmann::json(*s.slipIndicator) : nlohmann::json();
  if (s.controller) j["controller"] = toJson(*s.controller);
  if (s.truth) j["truth"] = toJson(*s.truth);
  if (!s.error.empty()) j["error"] = s.error;
  if (!s.torqueOffCause.empty()) j["torque_off_cause"] = s.torqueOffCause;
  return j;
}

nlohmann::json toJson(const SessionManifest& m) {
  const auto orNull = [](const auto& v) { return v ? toJson(*v) : nlohmann::json(); };
  nlohmann::json j = {
      {"format", std::string(kSessionFormat)},
      {"schema_version", kSessionSchemaVersion},
      {"program_version", m.programVersion},
      {"start_time", m.startTime},
      {"parameters", orNull(m.parameters)},
      {"plan", orNull(m.plan)},
      {"ports", orNull(m.ports)},
      {"calibration",
       m.calibration ? nlohmann::json::parse(dxl::toJson(*m.calibration)) : nlohmann::json()},
      {"samples_file", m.samplesFile},
      {"columns", m.columns}};
  if (m.imuCorrection) {
    const ImuCorrection& c = *m.imuCorrection;
    j["imu_correction"] = {
        {"gyro_bias_dps", {c.gyroBiasDps.x(), c.gyroBiasDps.y(), c.gyroBiasDps.z()}},
        {"mount_roll_deg", c.mountRollDeg},
        {"mount_pitch_deg", c.mountPitchDeg}};
  }
  if (m.endTime) j["end_time"] = *m.endTime;
  if (m.rows) j["rows"] = *m.rows;
  if (m.summary) j["summary"] = toJson(*m.summary);
  return j;
}

ManifestRead manifestFromJson(const nlohmann::json& j) {
  try {
    return ManifestRead{manifestFrom(j), {}};
  } catch (const FieldError& e) {
    return ManifestRead{std::nullopt, e.what()};
  }
}

ManifestRead parseManifest(std::string_view text) {
  try {
    return manifestFromJson(nlohmann::json::parse(text.begin(), text.end()));
  } catch (const nlohmann::json::parse_error& e) {
    return ManifestRead{std::nullopt, std::string("not valid JSON: ") + e.what()};
  } catch (const nlohmann::json::out_of_range& e) {
    // A number too large for a double (1e999): the parser reads it as JSON and cannot hold it.
    return ManifestRead{std::nullopt, std::string("a number out of range: ") + e.what()};
  }
}

}  // namespace ballcloth::device
