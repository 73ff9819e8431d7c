#include "device/hand/bench_profile.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "device/recording/atomic_file.h"

namespace ballcloth::device {
namespace {

using Code = ProfileProblemCode;

// A refusal that names the field.
struct FieldError : std::runtime_error {
  explicit FieldError(ProfileProblem p) : std::runtime_error(describe(p)), problem(std::move(p)) {}
  ProfileProblem problem;
};

// The offending value as JSON text, short enough for a message.
std::string shown(const nlohmann::json& v) {
  std::string text = v.dump();
  constexpr std::size_t kMax = 40;
  if (text.size() > kMax) text = text.substr(0, kMax - 3) + "...";
  return text;
}

[[noreturn]] void fail(Code code, const std::string& field, const nlohmann::json* value = nullptr,
                       double lo = 0.0, double hi = 0.0) {
  ProfileProblem p;
  p.code = code;
  p.field = field;
  if (value != nullptr) p.value = shown(*value);
  p.lo = lo;
  p.hi = hi;
  throw FieldError(std::move(p));
}

const nlohmann::json& objectAt(const nlohmann::json& j, const std::string& key, const std::string& field) {
  const nlohmann::json& v = j.at(key);
  if (!v.is_object()) fail(Code::kNotAnObject, field, &v);
  return v;
}

std::string textAt(const nlohmann::json& j, const std::string& key, const std::string& field) {
  if (!j.contains(key)) return {};
  if (!j.at(key).is_string()) fail(Code::kNotText, field, &j.at(key));
  return j.at(key).get<std::string>();
}

double numberAt(const nlohmann::json& j, const std::string& key, const std::string& field,
                double otherwise) {
  if (!j.contains(key)) return otherwise;
  const nlohmann::json& v = j.at(key);
  if (!v.is_number() || !std::isfinite(v.get<double>())) fail(Code::kNotNumber, field, &v);
  return v.get<double>();
}

int integerAt(const nlohmann::json& j, const std::string& key, const std::string& field, int lo,
              int hi) {
  if (!j.contains(key)) return 0;
  const nlohmann::json& v = j.at(key);
  if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi) {
    fail(Code::kNotWholeNumber, field, &v, lo, hi);
  }
  return v.get<int>();
}

Eigen::Vector3d vectorAt(const nlohmann::json& j, const std::string& key, const std::string& field) {
  const nlohmann::json& v = j.at(key);
  if (!v.is_array() || v.size() != 3) fail(Code::kNotThreeNumbers, field, &v);
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) {
    if (!v[i].is_number() || !std::isfinite(v[i].get<double>())) {
      fail(Code::kNotThreeNumbers, field, &v);
    }
    out[i] = v[i].get<double>();
  }
  return out;
}

void checkKeys(const nlohmann::json& j, std::initializer_list<std::string_view> known,
               const std::string& where) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool ok = false;
    for (std::string_view k : known) ok = ok || it.key() == k;
    if (!ok) fail(Code::kUnknownField, where.empty() ? it.key() : where + "." + it.key());
  }
}

// The IMU correction's own check (imu_correction.h) names the field first ("mount_roll_deg: ...");
// its ranges are the ones below.
void checkCorrection(const nlohmann::json& imu, const ImuCorrection& c) {
  const std::optional<std::string> e = validate(c);
  if (!e) return;
  const std::string key = e->substr(0, e->find(':'));
  const double limit = key == "gyro_bias_dps" ? 2000.0 : 90.0;
  const nlohmann::json* value = imu.contains(key) ? &imu.at(key) : nullptr;
  fail(Code::kOutOfRange, "imu." + key, value, -limit, limit);
}

ProfilePort portFrom(const nlohmann::json& j, const std::string& where,
                     std::initializer_list<std::string_view> extraKeys = {}) {
  std::vector<std::string_view> keys{"port", "usb_serial", "baud"};
  keys.insert(keys.end(), extraKeys.begin(), extraKeys.end());
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool ok = false;
    for (std::string_view k : keys) ok = ok || it.key() == k;
    if (!ok) fail(Code::kUnknownField, where + "." + it.key());
  }
  ProfilePort p;
  p.path = textAt(j, "port", where + ".port");
  p.usbSerial = textAt(j, "usb_serial", where + ".usb_serial");
  p.baud = integerAt(j, "baud", where + ".baud", 0, 4000000);
  return p;
}

nlohmann::json toJson(const ProfilePort& p) {
  return {{"port", p.path}, {"usb_serial", p.usbSerial}, {"baud", p.baud}};
}

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

BenchProfile profileFrom(const nlohmann::json& j) {
  checkKeys(j, {"format", "version", "servo", "imu", "calibration", "geometry", "bench_model"}, "");
  BenchProfile p;
  if (j.contains("servo") && !j.at("servo").is_null()) {
    p.servo = portFrom(objectAt(j, "servo", "servo"), "servo");
  }
  if (j.contains("imu") && !j.at("imu").is_null()) {
    const nlohmann::json& imu = objectAt(j, "imu", "imu");
    ProfileImu i;
    i.port = portFrom(imu, "imu",
                      {"rate_hz", "gyro_bias_dps", "gyro_std_dps", "mount_roll_deg", "mount_pitch_deg"});
    i.rateHz = integerAt(imu, "rate_hz", "imu.rate_hz", 0, 1000);
    if (imu.contains("gyro_bias_dps")) {
      i.correction.gyroBiasDps = vectorAt(imu, "gyro_bias_dps", "imu.gyro_bias_dps");
    }
    if (imu.contains("gyro_std_dps")) i.gyroStdDps = vectorAt(imu, "gyro_std_dps", "imu.gyro_std_dps");
    i.correction.mountRollDeg = numberAt(imu, "mount_roll_deg", "imu.mount_roll_deg", 0.0);
    i.correction.mountPitchDeg = numberAt(imu, "mount_pitch_deg", "imu.mount_pitch_deg", 0.0);
    checkCorrection(imu, i.correction);
    p.imu = i;
  }
  if (j.contains("calibration") && !j.at("calibration").is_null()) {
    const dxl::CalibrationLoad c = dxl::parseCalibrationJson(objectAt(j, "calibration", "calibration").dump());
    if (!c.calibration) {
      ProfileProblem bad;
      bad.code = Code::kBadCalibration;
      bad.field = "calibration";
      bad.calibration = c.problem;
      bad.detail = c.error;
      throw FieldError(std::move(bad));
    }
    p.calibration = c.calibration;
  }
  if (j.contains("geometry") && !j.at("geometry").is_null()) {
    const nlohmann::json& g = objectAt(j, "geometry", "geometry");
    checkKeys(g, {"a", "A", "R"}, "geometry");
    model::Params params;
    params.a = numberAt(g, "a", "geometry.a", params.a);
    params.A = numberAt(g, "A", "geometry.A", params.A);
    params.R = numberAt(g, "R", "geometry.R", params.R);
    if (auto e = model::validate(params)) {
      ProfileProblem bad;
      bad.code = Code::kBadGeometry;
      bad.field = "geometry";
      bad.geometry = params;
      bad.detail = *e;
      throw FieldError(std::move(bad));
    }
    p.geometry = params;
  }
  if (j.contains("bench_model")) {
    const nlohmann::json& m = j.at("bench_model");
    if (!m.is_null() && !m.is_object()) fail(Code::kNotObjectOrNull, "bench_model", &m);
    p.benchModel = m;
  }
  return p;
}

}  // namespace

nlohmann::json toJson(const BenchProfile& p) {
  nlohmann::json j = {{"format", std::string(kBenchProfileFormat)}, {"version", kBenchProfileVersion}};
  j["servo"] = p.servo ? toJson(*p.servo) : nlohmann::json();
  if (p.imu) {
    nlohmann::json imu = toJson(p.imu->port);
    imu["rate_hz"] = p.imu->rateHz;
    imu["gyro_bias_dps"] = vec(p.imu->correction.gyroBiasDps);
    if (p.imu->gyroStdDps) imu["gyro_std_dps"] = vec(*p.imu->gyroStdDps);
    imu["mount_roll_deg"] = p.imu->correction.mountRollDeg;
    imu["mount_pitch_deg"] = p.imu->correction.mountPitchDeg;
    j["imu"] = imu;
  } else {
    j["imu"] = nullptr;
  }
  j["calibration"] =
      p.calibration ? nlohmann::json::parse(dxl::toJson(*p.calibration)) : nlohmann::json();
  j["geometry"] = p.geometry ? nlohmann::json{{"a", p.geometry->a}, {"A", p.geometry->A}, {"R", p.geometry->R}}
                             : nlohmann::json();
  j["bench_model"] = p.benchModel.is_object() ? p.benchModel : nlohmann::json();
  return j;
}

std::string toJsonText(const BenchProfile& p) { return toJson(p).dump(2) + "\n"; }

std::string describe(const ProfileProblem& p) {
  const std::string got = p.value.empty() ? std::string() : ", got " + p.value;
  const auto number = [](double x) {
    if (x == std::floor(x) && std::abs(x) < 1e15) return std::to_string(static_cast<long long>(x));
    std::ostringstream r;
    r << x;
    return r.str();
  };
  const auto range = [&] { return number(p.lo) + ".." + number(p.hi); };
  switch (p.code) {
    case Code::kNone:
      return {};
    case Code::kUnreadable:
      return "cannot read bench profile " + p.path + " (missing or not readable)";
    case Code::kNotJson:
      return "not valid JSON (the file is damaged or truncated)";
    case Code::kNotObject:
      return "the top level must be a JSON object";
    case Code::kNotProfile:
      return "format: not a bench profile (expected \"" + std::string(kBenchProfileFormat) +
             "\" or a fingertip calibration)" + got;
    case Code::kBadVersion:
      return "version: expected a whole number from 1" + got;
    case Code::kNewerVersion:
      return "version: " + p.value + " is newer than this program reads (up to " +
             std::to_string(kBenchProfileVersion) + "); use a newer ballcloth";
    case Code::kUnknownField:
      return p.field + ": unknown field";
    case Code::kNotAnObject:
      return p.field + ": expected an object" + got;
    case Code::kNotObjectOrNull:
      return p.field + ": expected an object or null" + got;
    case Code::kNotText:
      return p.field + ": expected text" + got;
    case Code::kNotNumber:
      return p.field + ": expected a number" + got;
    case Code::kNotWholeNumber:
      return p.field + ": expected a whole number " + range() + got;
    case Code::kNotThreeNumbers:
      return p.field + ": expected 3 numbers [x, y, z]" + got;
    case Code::kOutOfRange:
      return p.field + ": must be within " + range() + got;
    case Code::kBadGeometry:
    case Code::kBadCalibration:
      return p.field + ": " + p.detail;
    case Code::kUnexpected:
      return "unexpected content: " + p.detail;
  }
  return {};
}

ProfileLoad parseBenchProfile(std::string_view text) {
  ProfileLoad out;
  const auto refuse = [&out](ProfileProblem p) {
    out.problem = std::move(p);
    out.error = describe(out.problem);
    return out;
  };
  const auto problem = [](Code code, const nlohmann::json* value = nullptr) {
    ProfileProblem p;
    p.code = code;
    if (value != nullptr) p.value = shown(*value);
    return p;
  };
  const nlohmann::json j = nlohmann::json::parse(text.begin(), text.end(), nullptr, false);
  if (j.is_discarded()) return refuse(problem(Code::kNotJson));
  if (!j.is_object()) return refuse(problem(Code::kNotObject));
  const auto format = j.find("format");
  if (format != j.end() && format->is_string() &&
      format->get<std::string>() == "ballcloth-fingertip-calibration") {
    const dxl::CalibrationLoad c = dxl::parseCalibrationJson(text);
    if (!c.calibration) {
      ProfileProblem bad = problem(Code::kBadCalibration);
      bad.calibration = c.problem;
      bad.detail = c.error;
      out.problem = std::move(bad);
      out.error = c.error;  // the whole file is the calibration: no field to name
      return out;
    }
    BenchProfile p;
    p.calibration = c.calibration;
    out.profile = p;
    out.fromCalibrationFile = true;
    out.note = "a fingertip calibration file: read as a bench profile with only the calibration "
               "(no ports, IMU bias or geometry); save the profile to keep the rest";
    return out;
  }
  if (format == j.end() || !format->is_string() ||
      format->get<std::string>() != kBenchProfileFormat) {
    return refuse(problem(Code::kNotProfile, format == j.end() ? nullptr : &*format));
  }
  const auto version = j.find("version");
  if (version == j.end() || !version->is_number_integer() || version->get<long long>() < 1) {
    return refuse(problem(Code::kBadVersion, version == j.end() ? nullptr : &*version));
  }
  if (version->get<long long>() > kBenchProfileVersion) {
    return refuse(problem(Code::kNewerVersion, &*version));
  }
  try {
    out.profile = profileFrom(j);
  } catch (const FieldError& e) {
    return refuse(e.problem);
  } catch (const nlohmann::json::exception& e) {
    ProfileProblem bad = problem(Code::kUnexpected);
    bad.detail = e.what();
    return refuse(std::move(bad));
  }
  return out;
}

std::string saveBenchProfile(const std::string& path, const BenchProfile& p) {
  if (p.calibration) {
    if (auto e = dxl::validate(*p.calibration)) return "not saving an invalid calibration: " + *e;
  }
  if (p.imu) {
    if (auto e = validate(p.imu->correction)) return "not saving an invalid IMU correction: " + *e;
  }
  return writeFileAtomically(path, toJsonText(p));
}

ProfileLoad loadBenchProfile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    ProfileLoad out;
    out.problem.code = Code::kUnreadable;
    out.problem.path = path;
    out.error = describe(out.problem);
    return out;
  }
  std::ostringstream text;
  text << in.rdbuf();
  ProfileLoad load = parseBenchProfile(text.str());
  load.problem.path = path;
  if (!load.profile) load.error = "bench profile " + path + ": " + load.error;
  if (!load.note.empty()) load.note = path + ": " + load.note;
  return load;
}

void applyBenchProfile(const BenchProfile& p, const std::vector<PortInfo>& ports,
                       bool withGeometry, HandOptions& options) {
  options.kind = HandKind::kSerial;
  const SerialHandPorts defaults;
  if (p.servo) {
    if (options.serial.servoPort.empty()) options.serial.servoPort = resolvePortPath(*p.servo, ports);
    if (options.serial.servoBaud == defaults.servoBaud && p.servo->baud != 0) {
      options.serial.servoBaud = p.servo->baud;
    }
  }
  if (p.imu) {
    if (options.serial.imuPort.empty()) options.serial.imuPort = resolvePortPath(p.imu->port, ports);
    if (options.serial.imuBaud == defaults.imuBaud) options.serial.imuBaud = p.imu->port.baud;
    options.imuCorrection = p.imu->correction;
  }
  if (p.calibration) options.calibration = *p.calibration;
  if (withGeometry && p.geometry) {
    options.params.a = p.geometry->a;
    options.params.A = p.geometry->A;
    options.params.R = p.geometry->R;
  }
}

std::string resolvePortPath(const ProfilePort& port, const std::vector<PortInfo>& ports) {
  SavedPort saved;
  saved.path = port.path;
  saved.serialNumber = port.usbSerial;
  if (auto found = findSavedPort(saved, ports)) return found->path;
  return port.path;
}

}  // namespace ballcloth::device
