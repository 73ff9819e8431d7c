#include "device/dynamixel/fingertip_calibration.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "device/dynamixel/control_table.h"
#include "device/dynamixel/packet.h"
#include "device/recording/replace_file.h"

namespace ballcloth::device::dxl {
namespace {

constexpr const char* kFormat = "ballcloth-fingertip-calibration";
constexpr int kVersion = 1;

CalibrationLoad failure(std::string message) { return {std::nullopt, std::move(message)}; }

// Reads one finger; returns an error naming the field, empty on success.
std::string readFinger(const nlohmann::json& j, std::size_t index, FingerCalibration& f) {
  const std::string where = "fingers[" + std::to_string(index) + "]";
  if (!j.is_object()) return where + " is not an object";
  auto integer = [&](const char* key, std::int64_t& out) -> std::string {
    const auto it = j.find(key);
    if (it == j.end()) return where + "." + key + " is missing";
    if (!it->is_number_integer()) return where + "." + key + " must be an integer";
    out = it->get<std::int64_t>();
    return {};
  };
  std::int64_t id = 0;
  std::int64_t zero = 0;
  std::int64_t sign = 0;
  for (auto [key, out] : {std::pair{"servo_id", &id}, {"zero_ticks", &zero}, {"sign", &sign}}) {
    if (std::string e = integer(key, *out); !e.empty()) return e;
  }
  const auto mm = j.find("mm_per_tick");
  if (mm == j.end()) return where + ".mm_per_tick is missing";
  if (!mm->is_number()) return where + ".mm_per_tick must be a number";
  if (id < 0 || id > kMaxId) return where + ".servo_id must be 0..252, got " + std::to_string(id);
  if (zero < 0 || zero > kMaxPositionTicks) {
    return where + ".zero_ticks must be 0..4095, got " + std::to_string(zero);
  }
  if (sign != 1 && sign != -1) return where + ".sign must be 1 or -1, got " + std::to_string(sign);
  f.servoId = static_cast<std::uint8_t>(id);
  f.zeroTicks = static_cast<std::int32_t>(zero);
  f.sign = static_cast<int>(sign);
  f.mmPerTick = mm->get<double>();
  return {};
}

}  // namespace

double FingerCalibration::toMm(std::int32_t ticks) const {
  return sign * (ticks - zeroTicks) * mmPerTick;
}

std::int32_t FingerCalibration::toTicks(double zMm) const {
  return zeroTicks + static_cast<std::int32_t>(std::lround(zMm / (sign * mmPerTick)));
}

std::optional<std::string> validate(const FingertipCalibration& c) {
  for (std::size_t i = 0; i < c.fingers.size(); ++i) {
    const FingerCalibration& f = c.fingers[i];
    const std::string where = "finger " + std::to_string(i + 1) + ": ";
    if (f.servoId > kMaxId) return where + "servo id must be 0..252";
    if (f.sign != 1 && f.sign != -1) return where + "sign must be 1 or -1";
    if (!std::isfinite(f.mmPerTick) || f.mmPerTick <= 0.0) {
      return where + "mm per tick must be a positive number";
    }
    if (f.zeroTicks < 0 || f.zeroTicks > kMaxPositionTicks)
      return where + "zero ticks must be 0..4095";
  }
  if (c.fingers[0].servoId == c.fingers[1].servoId) {
    return "both fingers use servo id " + std::to_string(c.fingers[0].servoId);
  }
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
  if (j.is_discarded()) return failure("not valid JSON (the file is damaged or truncated)");
  if (!j.is_object()) return failure("the top level must be a JSON object");
  const auto format = j.find("format");
  if (format == j.end() || !format->is_string() || format->get<std::string>() != kFormat) {
    return failure(std::string("not a fingertip calibration (\"format\" must be \"") + kFormat +
                   "\")");
  }
  const auto version = j.find("version");
  if (version == j.end() || !version->is_number_integer() ||
      version->get<std::int64_t>() != kVersion) {
    return failure("unsupported calibration version (this program reads version " +
                   std::to_string(kVersion) + ")");
  }
  const auto fingers = j.find("fingers");
  if (fingers == j.end() || !fingers->is_array() || fingers->size() != 2) {
    return failure("\"fingers\" must be an array of exactly 2 entries");
  }
  FingertipCalibration c;
  for (std::size_t i = 0; i < 2; ++i) {
    if (std::string e = readFinger((*fingers)[i], i, c.fingers[i]); !e.empty()) return failure(e);
  }
  if (auto e = validate(c)) return failure(*e);
  return {c, {}};
}

std::string saveCalibration(const std::string& path, const FingertipCalibration& c) {
  if (auto e = validate(c)) return "not saving an invalid calibration: " + *e;
  return replaceFile(path, toJson(c));
}

CalibrationLoad loadCalibration(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return failure("cannot read calibration file " + path + " (missing or not readable)");
  std::ostringstream text;
  text << in.rdbuf();
  CalibrationLoad load = parseCalibrationJson(text.str());
  if (!load.calibration) load.error = "calibration file " + path + ": " + load.error;
  return load;
}

}  // namespace ballcloth::device::dxl
