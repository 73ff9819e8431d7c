#include "app/common/bench_model_options.h"

#include <charconv>
#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace ballcloth::app {
namespace {

using device::BenchModel;

// One single-ingredient flag: its name, where it lives in BenchModelCliOptions and in BenchModel.
struct ScalarFlag {
  const char* name;
  std::optional<double> BenchModelCliOptions::*given;
  std::function<void(BenchModel&, double)> set;
  std::function<std::optional<double>(const BenchModel&)> get;
};

std::string physicsFlagName(device::PhysicsSetting s) {
  std::string name = std::string("--physics-") + device::info(s).key;
  for (char& c : name) {
    if (c == '_') c = '-';
  }
  return name;
}

const std::vector<ScalarFlag>& scalarFlags() {
  static const std::vector<ScalarFlag> flags = {
      {"--spin-efficiency (--rolling-efficiency)", &BenchModelCliOptions::spinEfficiency,
       [](BenchModel& b, double v) { b.spinEfficiency = v; },
       [](const BenchModel& b) { return std::optional(b.spinEfficiency); }},
      {"--roll-efficiency", &BenchModelCliOptions::rollEfficiency,
       [](BenchModel& b, double v) { b.rollEfficiency = v; },
       [](const BenchModel& b) { return std::optional(b.rollEfficiency); }},
      {"--bench-a", &BenchModelCliOptions::a, [](BenchModel& b, double v) { b.a = v; },
       [](const BenchModel& b) { return b.a; }},
      {"--bench-A", &BenchModelCliOptions::A, [](BenchModel& b, double v) { b.A = v; },
       [](const BenchModel& b) { return b.A; }},
      {"--bench-R", &BenchModelCliOptions::R, [](BenchModel& b, double v) { b.R = v; },
       [](const BenchModel& b) { return b.R; }},
      {"--servo-lag-s", &BenchModelCliOptions::servoLagS,
       [](BenchModel& b, double v) { b.servoLagS = v; },
       [](const BenchModel& b) { return std::optional(b.servoLagS); }},
      {"--backlash-mm", &BenchModelCliOptions::backlashMm,
       [](BenchModel& b, double v) { b.backlashMm = v; },
       [](const BenchModel& b) { return std::optional(b.backlashMm); }},
      {"--noise-dps", &BenchModelCliOptions::noiseDps,
       [](BenchModel& b, double v) { b.gyroNoiseDps = v; },
       [](const BenchModel& b) { return std::optional(b.gyroNoiseDps); }},
      {"--acc-noise-g", &BenchModelCliOptions::accNoiseG,
       [](BenchModel& b, double v) { b.accNoiseG = v; },
       [](const BenchModel& b) { return std::optional(b.accNoiseG); }},
      {"--imu-rate-hz", &BenchModelCliOptions::imuRateHz,
       [](BenchModel& b, double v) { b.imuRateHz = v; },
       [](const BenchModel& b) { return std::optional(b.imuRateHz); }},
  };
  return flags;
}

// Shortest text that reads back as the same double.
std::string exactText(double v) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, r.ptr);
}

// The preset a bench model started from: its name before "+overrides", ideal when unknown.
BenchModel basePreset(const BenchModel& b) {
  const std::string name = b.preset.substr(0, b.preset.find('+'));
  return device::benchPreset(name).value_or(BenchModel{});
}

void checkAlone(const std::string& flag, const BenchModel& withFlag) {
  if (auto e = device::validate(withFlag)) throw std::invalid_argument(flag + ": " + *e);
}

}  // namespace

void addBenchModelOptions(CLI::App& app, BenchModelCliOptions& o) {
  std::string presets;
  for (const auto& name : device::benchPresetNames())
    presets += (presets.empty() ? "" : "|") + name;
  app.add_option("--bench-preset", o.preset,
                 "simulated bench: " + presets +
                     " (default ideal: the planner's own model; paper: a calibrated model, not "
                     "data, tuned so the open-loop method lands near the paper's measured losses; "
                     "physics: the ball and the cloth simulated in MuJoCo, a model too, not data, "
                     "tuned to nothing measured, docs/model.md)");
  app.add_option("--bench-model", o.file,
                 "simulated bench: JSON file with the bench model's names (roll_efficiency, "
                 "spin_efficiency, a, A, R, servo_lag_s, backlash_mm, noise_dps, gyro_bias_dps, "
                 "acc_noise_g, imu_rate_hz, preset, plant, physics), over the preset");
  app.add_option("--spin-efficiency,--rolling-efficiency", o.spinEfficiency,
                 "simulated bench: the ball's spin about the vertical as a fraction of what its "
                 "real rolling implies, (0, 1]");
  app.add_option(
      "--roll-efficiency", o.rollEfficiency,
      "simulated bench: micro-slip, the ball's horizontal rotation as a fraction of what "
      "the contact point's motion implies, (0, 1]");
  app.add_option("--bench-a", o.a, "simulated bench: its real fingertip triangle side, mm");
  app.add_option("--bench-A", o.A, "simulated bench: its real cloth triangle side, mm");
  app.add_option("--bench-R", o.R, "simulated bench: its real ball radius, mm");
  app.add_option("--servo-lag-s", o.servoLagS,
                 "simulated bench: first-order lag of each fingertip servo, time constant s");
  app.add_option("--backlash-mm", o.backlashMm,
                 "simulated bench: dead band of the fingertip drive on a reversal, mm");
  app.add_option("--noise-dps", o.noiseDps, "simulated bench: gyro white noise, deg/s (1 sigma)");
  app.add_option("--gyro-bias-dps", o.gyroBiasDps,
                 "simulated bench: constant gyro bias X,Y,Z in the ball's frame, deg/s")
      ->delimiter(',')
      ->expected(3);
  app.add_option("--acc-noise-g", o.accNoiseG,
                 "simulated bench: accelerometer white noise, g (1 sigma), [0, 1]; it reaches "
                 "the IMU's on-board angles through their fusion");
  app.add_option("--imu-rate-hz", o.imuRateHz, "simulated bench: IMU sample rate, Hz");
  addPhysicsOptions(app, o.physics, "simulated bench, --bench-preset physics only");
}

std::string PhysicsCliOptions::firstGiven() const {
  const auto infos = device::physicsSettingInfos();
  for (std::size_t i = 0; i < infos.size(); ++i) {
    if (given[i]) return physicsFlagName(infos[i].setting);
  }
  return {};
}

void addPhysicsOptions(CLI::App& app, PhysicsCliOptions& o, const std::string& what) {
  const device::PhysicsSettings defaults;
  const auto infos = device::physicsSettingInfos();
  for (std::size_t k = 0; k < infos.size(); ++k) {
    const device::PhysicsSettingInfo& i = infos[k];
    std::ostringstream help;
    help << what << ": " << i.name;
    if (*i.unit) help << ", " << i.unit;
    help << ", in [" << i.min << ", " << i.max << "] (default "
         << device::value(defaults, i.setting) << ")";
    app.add_option(physicsFlagName(i.setting), o.given[k], help.str());
  }
}

device::PhysicsSettings resolvePhysicsSettings(const PhysicsCliOptions& o,
                                               device::PhysicsSettings base) {
  const auto infos = device::physicsSettingInfos();
  for (std::size_t k = 0; k < infos.size(); ++k) {
    const std::optional<double>& v = o.given[k];
    if (!v) continue;
    const device::PhysicsSetting which = infos[k].setting;
    const std::string name = physicsFlagName(which);
    if (infos[k].integer && *v != std::round(*v)) {
      throw std::invalid_argument(name + ": must be a whole number, got " + exactText(*v));
    }
    device::PhysicsSettings alone;
    device::setValue(alone, which, *v);
    if (auto e = device::validate(alone)) throw std::invalid_argument(name + ": " + *e);
    device::setValue(base, which, *v);
  }
  return base;
}

BenchModel resolveBenchModel(const BenchModelCliOptions& o) {
  BenchModel b;
  if (!o.preset.empty()) {
    auto p = device::benchPreset(o.preset);
    if (!p) {
      std::string names;
      for (const auto& n : device::benchPresetNames()) names += (names.empty() ? "" : ", ") + n;
      throw std::invalid_argument("--bench-preset: unknown preset \"" + o.preset +
                                  "\" (known: " + names + ")");
    }
    b = *p;
  }
  if (!o.file.empty()) {
    try {
      b = device::loadBenchModel(o.file, b);
    } catch (const std::exception& e) {
      throw std::invalid_argument(std::string("--bench-model: ") + e.what());
    }
  }
  bool overridden = false;
  for (const ScalarFlag& f : scalarFlags()) {
    const std::optional<double>& v = o.*(f.given);
    if (!v) continue;
    BenchModel alone;
    f.set(alone, *v);
    checkAlone(f.name, alone);
    f.set(b, *v);
    overridden = true;
  }
  if (!o.gyroBiasDps.empty()) {
    if (o.gyroBiasDps.size() != 3) {
      throw std::invalid_argument("--gyro-bias-dps: expected X,Y,Z in deg/s");
    }
    BenchModel alone;
    alone.gyroBiasDps = {o.gyroBiasDps[0], o.gyroBiasDps[1], o.gyroBiasDps[2]};
    checkAlone("--gyro-bias-dps", alone);
    b.gyroBiasDps = alone.gyroBiasDps;
    overridden = true;
  }
  if (const std::string flag = o.physics.firstGiven(); !flag.empty()) {
    if (b.plant != device::PlantKind::kPhysics) {
      throw std::invalid_argument(
          flag + ": the physics settings are for the physics bench (--bench-preset physics)");
    }
    b.physics = resolvePhysicsSettings(o.physics, b.physics);
    overridden = true;
  }
  if (overridden && b.preset.find("+overrides") == std::string::npos) b.preset += "+overrides";
  if (auto e = device::validate(b)) {
    throw std::invalid_argument(*e + " (from --bench-preset, --bench-model and the bench flags)");
  }
  return b;
}

std::vector<std::string> benchModelArguments(const BenchModel& b) {
  BenchModel base = basePreset(b);
  // A plant the preset does not have (a file that chose it): start from the preset that has it.
  if (base.plant != b.plant) {
    base = *device::benchPreset(b.plant == device::PlantKind::kPhysics ? "physics" : "ideal");
  }
  std::vector<std::string> args = {"--bench-preset", base.preset};
  for (const ScalarFlag& f : scalarFlags()) {
    const std::optional<double> v = f.get(b);
    if (v && v != f.get(base)) {
      args.push_back(std::string(f.name).substr(0, std::string(f.name).find(' ')));
      args.push_back(exactText(*v));
    }
  }
  for (const device::PhysicsSettingInfo& i : device::physicsSettingInfos()) {
    const double v = device::value(b.physics, i.setting);
    if (v != device::value(base.physics, i.setting)) {
      args.push_back(physicsFlagName(i.setting));
      args.push_back(exactText(v));
    }
  }
  if (b.gyroBiasDps != base.gyroBiasDps) {
    args.push_back("--gyro-bias-dps");
    args.push_back(exactText(b.gyroBiasDps.x()) + "," + exactText(b.gyroBiasDps.y()) + "," +
                   exactText(b.gyroBiasDps.z()));
  }
  return args;
}

BenchModelResolve resolveBenchModelFor(const BenchModelCliOptions& o, bool simulatedHand) {
  BenchModelResolve r;
  try {
    r.model = resolveBenchModel(o);
  } catch (const std::invalid_argument& e) {
    r.error = e.what();
    return r;
  }
  if (!simulatedHand && !(r.model == device::BenchModel{})) {
    r.error =
        "the bench model options (--bench-preset, --spin-efficiency, ...) are for the simulated "
        "hand";
  }
  return r;
}

}  // namespace ballcloth::app
