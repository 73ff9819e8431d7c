#include "device/dynamixel/fingertip_calibration.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "device/common/atomic_file.h"
#include "device/dynamixel/control_table.h"
#include "device/dynamixel/packet.h"

namespace ballcloth::device::dxl {
namespace {

constexpr const char* kFormat = "ballcloth-fingertip-calibration";
constexpr int kVersion = 1;

using Code = CalibrationProblemCode;

CalibrationProblem problem(Code code, int finger = 0, std::string field = {}, double value = 0.0) {
  CalibrationProblem p;
  p.code = code;
  p.finger = finger;
  p.field = std::move(field);
  p.value = value;
  return p;
}

CalibrationLoad failure(CalibrationProblem p) {
  std::string text = describe(p);
  return {std::nullopt, std::move(text), std::move(p)};
}

// Reads one finger (1-based number); returns what is wrong with it, nothing on success.
std::optional<CalibrationProblem> readFinger(const nlohmann::json& j, int finger,
                                             FingerCalibration& f) {
  if (!j.is_object()) return problem(Code::kFingerNotObject, finger);
  std::int64_t id = 0;
  std::int64_t zero = 0;
  std::int64_t sign = 0;
  for (auto [key, out] : {std::pair{"servo_id", &id}, {"zero_ticks", &zero}, {"sign", &sign}}) {
    const auto it = j.find(key);
    if (it == j.end()) return problem(Code::kMissing, finger, key);
    if (!it->is_number_integer()) return problem(Code::kNotInteger, finger, key);
    *out = it->get<std::int64_t>();
  }
  const auto mm = j.find("mm_per_tick");
  if (mm == j.end()) return problem(Code::kMissing, finger, "mm_per_tick");
  if (!mm->is_number()) return problem(Code::kNotNumber, finger, "mm_per_tick");
  if (id < 0 || id > kMaxId) {
    return problem(Code::kOutOfRange, finger, "servo_id", static_cast<double>(id));
  }
  if (zero < 0 || zero > kMaxPositionTicks) {
    return problem(Code::kOutOfRange, finger, "zero_ticks", static_cast<double>(zero));
  }
  if (sign != 1 && sign != -1) {
    return problem(Code::kOutOfRange, finger, "sign", static_cast<double>(sign));
  }
  f.servoId = static_cast<std::uint8_t>(id);
  f.zeroTicks = static_cast<std::int32_t>(zero);
  f.sign = static_cast<int>(sign);
  f.mmPerTick = mm->get<double>();
  return std::nullopt;
}

std::string numberText(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The range a field must lie in, as the messages say it.
const char* rangeText(const std::string& field) {
  if (field == "servo_id") return "0..252";
  if (field == "zero_ticks") return "0..4095";
  if (field == "sign") return "1 or -1";
  return "a positive number";
}

}  // namespace

double FingerCalibration::toMm(std::int32_t ticks) const {
  return sign * (ticks - zeroTicks) * mmPerTick;
}

std::int32_t FingerCalibration::toTicks(double zMm) const {
  return zeroTicks + static_cast<std::int32_t>(std::lround(zMm / (sign * mmPerTick)));
}

std::string describe(const CalibrationProblem& p) {
  const std::string where = "fingers[" + std::to_string(p.finger - 1) + "]";
  const std::string field = where + "." + p.field;
  switch (p.code) {
    case Code::kNone:
      return {};
    case Code::kUnreadable:
      return "missing or not readable";
    case Code::kNotJson:
      return "not valid JSON (the file is damaged or truncated)";
    case Code::kNotObject:
      return "the top level must be a JSON object";
    case Code::kNotCalibration:
      return std::string("not a fingertip calibration (\"format\" must be \"") + kFormat + "\")";
    case Code::kVersion:
      return "unsupported calibration version (this program reads version " +
             std::to_string(kVersion) + ")";
    case Code::kFingerCount:
      return "\"fingers\" must be an array of exactly 2 entries";
    case Code::kFingerNotObject:
      return where + " is not an object";
    case Code::kMissing:
      return field + " is missing";
    case Code::kNotInteger:
      return field + " must be an integer";
    case Code::kNotNumber:
      return field + " must be a number";
    case Code::kOutOfRange:
      return field + " must be " + rangeText(p.field) + ", got " + numberText(p.value);
    case Code::kSameServoId:
      return "both fingers use servo id " + numberText(p.value);
    case Code::kWriteFailed:
      return p.detail;
  }
  return "unknown calibration problem";
}

std::optional<CalibrationProblem> checkCalibration(const FingertipCalibration& c) {
  for (std::size_t i = 0; i < c.fingers.size(); ++i) {
    const FingerCalibration& f = c.fingers[i];
    const int finger = static_cast<int>(i) + 1;
    if (f.servoId > kMaxId) return problem(Code::kOutOfRange, finger, "servo_id", f.servoId);
    if (f.sign != 1 && f.sign != -1) return problem(Code::kOutOfRange, finger, "sign", f.sign);
    if (!std::isfinite(f.mmPerTick) || f.mmPerTick <= 0.0) {
      return problem(Code::kOutOfRange, finger, "mm_per_tick", f.mmPerTick);
    }
    if (f.zeroTicks < 0 || f.zeroTicks > kMaxPositionTicks) {
      return problem(Code::kOutOfRange, finger, "zero_ticks", f.zeroTicks);
    }
  }
  if (c.fingers[0].servoId == c.fingers[1].servoId) {
    return problem(Code::kSameServoId, 0, {}, c.fingers[0].servoId);
  }
  return std::nullopt;
}

std::optional<std::string> validate(const FingertipCalibration& c) {
  if (auto p = checkCalibration(c)) return describe(*p);
  return std::nullopt;
}

std::string toJson(const FingertipCalibration& c) {
  nlohmann::json fingers = nlohmann::json::array();
  for (const FingerCalibration& f : c.fingers) {
    fingers.push_back({{"servo_id", f.servoId},
                       {"zero_ticks", f.zeroTicks},
                       {"sign", f.sign},
                       {"mm_per_tick", f.mmPerTick}});
  }
  const nlohmann::json j{{"format", kFormat}, {"version", kVersion}, {"fingers", fingers}};
  return j.dump(2) + "\n";
}

CalibrationLoad parseCalibrationJson(std::string_view text) {
  const nlohmann::json j = nlohmann::json::parse(text.begin(), text.end(), nullptr, false);
  if (j.is_discarded()) return failure(problem(Code::kNotJson));
  if (!j.is_object()) return failure(problem(Code::kNotObject));
  const auto format = j.find("format");
  if (format == j.end() || !format->is_string() || format->get<std::string>() != kFormat) {
    return failure(problem(Code::kNotCalibration));
  }
  const auto version = j.find("version");
  if (version == j.end() || !version->is_number_integer() ||
      version->get<std::int64_t>() != kVersion) {
    return failure(problem(Code::kVersion));
  }
  const auto fingers = j.find("fingers");
  if (fingers == j.end() || !fingers->is_array() || fingers->size() != 2) {
    return failure(problem(Code::kFingerCount));
  }
  FingertipCalibration c;
  for (std::size_t i = 0; i < 2; ++i) {
    if (auto p = readFinger((*fingers)[i], static_cast<int>(i) + 1, c.fingers[i])) {
      return failure(*p);
    }
  }
  if (auto p = checkCalibration(c)) return failure(*p);
  return {c, {}, {}};
}

CalibrationProblem writeCalibration(const std::string& path, const FingertipCalibration& c) {
  if (auto p = checkCalibration(c)) return *p;
  CalibrationProblem p;
  p.detail = writeFileAtomically(path, toJson(c));
  if (!p.detail.empty()) p.code = Code::kWriteFailed;
  return p;
}

std::string saveCalibration(const std::string& path, const FingertipCalibration& c) {
  const CalibrationProblem p = writeCalibration(path, c);
  if (p.code == Code::kNone || p.code == Code::kWriteFailed) return p.detail;
  return "not saving an invalid calibration: " + describe(p);
}

CalibrationLoad loadCalibration(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    CalibrationLoad load = failure(problem(Code::kUnreadable));
    load.error = "cannot read calibration file " + path + " (missing or not readable)";
    return load;
  }
  std::ostringstream text;
  text << in.rdbuf();
  CalibrationLoad load = parseCalibrationJson(text.str());
  if (!load.calibration) load.error = "calibration file " + path + ": " + load.error;
  return load;
}

}  // namespace ballcloth::device::dxl
