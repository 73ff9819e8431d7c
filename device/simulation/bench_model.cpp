#include "device/simulation/bench_model.h"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace ballcloth::device {
namespace {

bool inUnit(double v) { return std::isfinite(v) && v > 0.0 && v <= 1.0; }

std::string text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

double number(const nlohmann::json& j, const char* key) {
  const auto& v = j.at(key);
  if (!v.is_number()) {
    throw std::invalid_argument(std::string("bench model: \"") + key + "\" must be a number");
  }
  return v.get<double>();
}

}  // namespace

const char* text(PlantKind k) { return k == PlantKind::kPhysics ? "physics" : "quasi_static"; }

std::optional<PlantKind> plantKindFromText(std::string_view s) {
  if (s == "quasi_static") return PlantKind::kQuasiStatic;
  if (s == "physics") return PlantKind::kPhysics;
  return std::nullopt;
}

std::vector<std::string> benchPresetNames() { return {"ideal", "paper", "physics"}; }

std::optional<BenchModel> benchPreset(std::string_view name) {
  if (name == "ideal") return BenchModel{};
  if (name == "paper") {
    // A calibrated model, not data: chosen so that the open-loop method on this simulation lands
    // near the paper's measurements (docs/model.md, "The simulated bench").
    BenchModel b;
    b.preset = "paper";
    b.rollEfficiency = 0.9;
    b.spinEfficiency = 0.55;
    b.servoLagS = 0.04;
    b.backlashMm = 0.05;
    b.gyroNoiseDps = 0.3;
    return b;
  }
  if (name == "physics") {
    // A model, not data: the physics bench at its default settings, servos and IMU ideal.
    BenchModel b;
    b.preset = "physics";
    b.plant = PlantKind::kPhysics;
    return b;
  }
  return std::nullopt;
}

std::optional<std::string> validate(const BenchModel& b) {
  if (!inUnit(b.rollEfficiency)) {
    return "bench model: roll efficiency must be in (0, 1], got " + text(b.rollEfficiency);
  }
  if (!inUnit(b.spinEfficiency)) {
    return "bench model: spin efficiency must be in (0, 1], got " + text(b.spinEfficiency);
  }
  for (const auto& [name, v] : {std::pair{"a", b.a}, std::pair{"A", b.A}, std::pair{"R", b.R}}) {
    if (v && (!std::isfinite(*v) || *v <= 0.0)) {
      return std::string("bench model: ") + name + " must be a positive length in mm, got " +
             text(*v);
    }
  }
  if (!std::isfinite(b.servoLagS) || b.servoLagS < 0.0 || b.servoLagS > 1.0) {
    return "bench model: servo lag must be in [0, 1] s, got " + text(b.servoLagS);
  }
  if (!std::isfinite(b.backlashMm) || b.backlashMm < 0.0 || b.backlashMm > 5.0) {
    return "bench model: backlash must be in [0, 5] mm, got " + text(b.backlashMm);
  }
  if (!std::isfinite(b.gyroNoiseDps) || b.gyroNoiseDps < 0.0) {
    return "bench model: gyro noise must be >= 0 deg/s, got " + text(b.gyroNoiseDps);
  }
  if (!b.gyroBiasDps.allFinite() || b.gyroBiasDps.cwiseAbs().maxCoeff() > 100.0) {
    return "bench model: gyro bias must be within +-100 deg/s per axis";
  }
  if (!std::isfinite(b.accNoiseG) || b.accNoiseG < 0.0 || b.accNoiseG > 1.0) {
    return "bench model: accelerometer noise must be in [0, 1] g, got " + text(b.accNoiseG);
  }
  if (!std::isfinite(b.imuRateHz) || b.imuRateHz <= 0.0 || b.imuRateHz > 1000.0) {
    return "bench model: IMU rate must be in (0, 1000] Hz, got " + text(b.imuRateHz);
  }
  if (auto e = model::validate(benchParams(model::Params{}, b))) return "bench model: " + *e;
  if (auto e = validate(b.physics)) return "bench model: " + *e;
  if (b.plant == PlantKind::kPhysics) {
    // On the physics bench the losses emerge from the contact; there is nothing to set.
    for (const auto& [name, v] :
         {std::pair{"spin", b.spinEfficiency}, std::pair{"roll", b.rollEfficiency}}) {
      if (v != 1.0) {
        return std::string("bench model: the physics bench takes no ") + name +
               " efficiency (its spin and roll losses emerge from the contact), got " + text(v);
      }
    }
  }
  return std::nullopt;
}

model::Params benchParams(const model::Params& planner, const BenchModel& b) {
  model::Params p = planner;
  if (b.a) p.a = *b.a;
  if (b.A) p.A = *b.A;
  if (b.R) p.R = *b.R;
  return p;
}

void applyToImu(const BenchModel& b, ImuModel& imu) {
  imu.rollingEfficiency = b.spinEfficiency;
  imu.rollEfficiency = b.rollEfficiency;
  imu.gyroNoiseDps = b.gyroNoiseDps;
  imu.gyroBiasDps = b.gyroBiasDps;
  imu.accNoiseG = b.accNoiseG;
}

nlohmann::json toJson(const BenchModel& b) {
  nlohmann::json j = {{"preset", b.preset},
                      {"roll_efficiency", b.rollEfficiency},
                      {"spin_efficiency", b.spinEfficiency},
                      {"servo_lag_s", b.servoLagS},
                      {"backlash_mm", b.backlashMm},
                      {"noise_dps", b.gyroNoiseDps},
                      {"gyro_bias_dps", {b.gyroBiasDps.x(), b.gyroBiasDps.y(), b.gyroBiasDps.z()}},
                      {"acc_noise_g", b.accNoiseG},
                      {"imu_rate_hz", b.imuRateHz}};
  if (b.a) j["a"] = *b.a;
  if (b.A) j["A"] = *b.A;
  if (b.R) j["R"] = *b.R;
  if (b.plant != PlantKind::kQuasiStatic) {
    j["plant"] = text(b.plant);
    j["physics"] = toJson(b.physics);
  }
  return j;
}

BenchModel benchModelFromJson(const nlohmann::json& j, const BenchModel& base) {
  if (!j.is_object()) throw std::invalid_argument("bench model: expected a JSON object");
  static const std::set<std::string> known = {
      "preset",      "roll_efficiency", "spin_efficiency", "a",         "A",
      "R",           "servo_lag_s",     "backlash_mm",     "noise_dps", "gyro_bias_dps",
      "acc_noise_g", "imu_rate_hz", "plant", "physics"};
  for (const auto& [key, value] : j.items()) {
    if (!known.count(key)) throw std::invalid_argument("bench model: unknown key \"" + key + "\"");
  }
  BenchModel b = base;
  if (j.contains("preset")) {
    if (!j["preset"].is_string()) {
      throw std::invalid_argument("bench model: \"preset\" must be a string");
    }
    // The name toJson() wrote: a preset, "+overrides" when the keys below change it.
    const auto label = j["preset"].get<std::string>();
    const auto name = label.substr(0, label.find('+'));
    auto p = benchPreset(name);
    if (!p || (label != name && label != name + "+overrides")) {
      throw std::invalid_argument("bench model: unknown preset \"" + label + "\"");
    }
    b = *p;
    b.preset = label;
  }
  bool overridden = false;
  const auto take = [&](const char* key, double& field) {
    if (j.contains(key)) {
      field = number(j, key);
      overridden = true;
    }
  };
  const auto takeLength = [&](const char* key, std::optional<double>& field) {
    if (j.contains(key)) {
      field = number(j, key);
      overridden = true;
    }
  };
  take("roll_efficiency", b.rollEfficiency);
  take("spin_efficiency", b.spinEfficiency);
  take("servo_lag_s", b.servoLagS);
  take("backlash_mm", b.backlashMm);
  take("noise_dps", b.gyroNoiseDps);
  take("acc_noise_g", b.accNoiseG);
  take("imu_rate_hz", b.imuRateHz);
  takeLength("a", b.a);
  takeLength("A", b.A);
  takeLength("R", b.R);
  if (j.contains("gyro_bias_dps")) {
    const auto& v = j["gyro_bias_dps"];
    if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() ||
        !v[2].is_number()) {
      throw std::invalid_argument("bench model: \"gyro_bias_dps\" must be [x, y, z] in deg/s");
    }
    b.gyroBiasDps = {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
    overridden = true;
  }
  if (j.contains("plant")) {
    const auto kind =
        j["plant"].is_string() ? plantKindFromText(j["plant"].get<std::string>()) : std::nullopt;
    if (!kind) {
      throw std::invalid_argument("bench model: \"plant\" must be \"quasi_static\" or \"physics\"");
    }
    b.plant = *kind;
    overridden = true;
  }
  if (j.contains("physics")) {
    try {
      b.physics = physicsSettingsFromJson(j["physics"], b.physics);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("bench model: \"physics\": ") + e.what());
    }
    overridden = true;
  }
  // "+overrides" when a key changed the preset (a key that repeats its value changes nothing).
  if (overridden && b.preset.find("+overrides") == std::string::npos) {
    auto reference = benchPreset(b.preset);
    if (reference) reference->preset = b.preset;
    if (!reference || !(*reference == b)) b.preset += "+overrides";
  }
  if (auto e = validate(b)) throw std::invalid_argument(*e);
  return b;
}

BenchModel loadBenchModel(const std::string& path, const BenchModel& base) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read bench model file " + path);
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": not valid JSON (" + e.what() + ")");
  }
  try {
    return benchModelFromJson(j, base);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace ballcloth::device
