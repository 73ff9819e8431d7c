#include "device/simulation/physics_settings.h"

#include <cmath>
#include <stdexcept>
#include <type_traits>

#include "model/number_text.h"

namespace ballcloth::device {
namespace {

using model::numberText;

constexpr PhysicsSettingInfo kInfos[] = {
    {PhysicsSetting::kLatticeDivisions, "lattice_divisions", "lattice divisions", "", 3, 16, true},
    {PhysicsSetting::kMemberShells, "member_shells", "member shells", "", 1, 6, true},
    {PhysicsSetting::kTimestep, "timestep_s", "timestep", "s", 5e-5, 0.002, false},
    {PhysicsSetting::kSolverIterations, "solver_iterations", "solver iterations", "", 1, 1000,
     true},
    {PhysicsSetting::kSolverTolerance, "solver_tolerance", "solver tolerance", "", 1e-12, 1e-2,
     false},
    {PhysicsSetting::kSlidingFriction, "sliding_friction", "sliding friction", "", 0.01, 2.0,
     false},
    {PhysicsSetting::kTorsionalFriction, "torsional_friction_mm", "torsional friction", "mm", 0.0,
     10.0, false},
    {PhysicsSetting::kClothMass, "cloth_mass_kg", "cloth mass", "kg", 2e-4, 0.05, false},
    {PhysicsSetting::kNodeDamping, "node_damping_ns_per_m", "node damping", "N s/m", 0.0, 1.0,
     false},
    {PhysicsSetting::kNodeArmature, "node_armature_kg", "node armature", "kg", 0.0, 0.01, false},
    {PhysicsSetting::kConstraintTimeConstant, "constraint_time_constant_s",
     "constraint time constant", "s", 1e-4, 0.05, false},
    {PhysicsSetting::kConstraintImpedance, "constraint_impedance", "constraint impedance", "", 0.9,
     0.9999, false},
    {PhysicsSetting::kBallInertiaFactor, "ball_inertia_factor", "ball inertia factor", "", 0.1, 0.7,
     false},
    {PhysicsSetting::kSettleDamping, "settle_damping_per_s", "settle damping", "1/s", 0.0, 100.0,
     false},
};

// Calls use() on the member that holds a setting (S: PhysicsSettings, const or not).
template <typename S, typename F>
decltype(auto) field(S& s, PhysicsSetting which, F&& use) {
  switch (which) {
    case PhysicsSetting::kLatticeDivisions:
      return use(s.latticeDivisions);
    case PhysicsSetting::kMemberShells:
      return use(s.memberShells);
    case PhysicsSetting::kTimestep:
      return use(s.timestepS);
    case PhysicsSetting::kSolverIterations:
      return use(s.solverIterations);
    case PhysicsSetting::kSolverTolerance:
      return use(s.solverTolerance);
    case PhysicsSetting::kSlidingFriction:
      return use(s.slidingFriction);
    case PhysicsSetting::kTorsionalFriction:
      return use(s.torsionalFrictionMm);
    case PhysicsSetting::kClothMass:
      return use(s.clothMassKg);
    case PhysicsSetting::kNodeDamping:
      return use(s.nodeDampingNsPerM);
    case PhysicsSetting::kNodeArmature:
      return use(s.nodeArmatureKg);
    case PhysicsSetting::kConstraintTimeConstant:
      return use(s.constraintTimeConstantS);
    case PhysicsSetting::kConstraintImpedance:
      return use(s.constraintImpedance);
    case PhysicsSetting::kBallInertiaFactor:
      return use(s.ballInertiaFactor);
    case PhysicsSetting::kSettleDamping:
      return use(s.settleDampingPerS);
  }
  throw std::logic_error("physics settings: unknown setting");
}

std::string withUnit(double v, const char* unit) {
  return *unit ? numberText(v) + " " + unit : numberText(v);
}

// Offline: half the lattice spacing, half the step, a converged solver. The torsional friction
// follows the nodes' share of the cloth (physics_settings.h).
PhysicsSettings finePreset() {
  PhysicsSettings s;
  s.latticeDivisions = 12;
  s.timestepS = 0.0005;
  s.solverIterations = 200;
  s.solverTolerance = 1e-8;
  s.torsionalFrictionMm = 0.6;
  return s;
}

// Faster, coarser: a lattice of 17 mm with the first three shells and a solver stopped early (at
// 50 iterations or a tolerance of 1e-5 the ball no longer comes to rest).
PhysicsSettings coarsePreset() {
  PhysicsSettings s;
  s.latticeDivisions = 5;
  s.memberShells = 3;
  s.solverIterations = 60;
  s.torsionalFrictionMm = 1.45;
  return s;
}

constexpr const char* kPresetNames[] = {"default", "fine", "coarse"};

}  // namespace

std::span<const PhysicsSettingInfo> physicsSettingInfos() { return kInfos; }

const PhysicsSettingInfo& info(PhysicsSetting s) {
  for (const auto& i : kInfos) {
    if (i.setting == s) return i;
  }
  throw std::logic_error("physics settings: unknown setting");
}

double value(const PhysicsSettings& s, PhysicsSetting which) {
  return field(s, which, [](const auto& v) { return static_cast<double>(v); });
}

void setValue(PhysicsSettings& s, PhysicsSetting which, double v) {
  field(s, which, [v](auto& f) {
    using T = std::remove_reference_t<decltype(f)>;
    if constexpr (std::is_integral_v<T>) {
      f = std::isfinite(v) && std::abs(v) < 1e9 ? static_cast<T>(std::lround(v)) : T{-1};
    } else {
      f = v;
    }
  });
}

std::optional<PhysicsSettingsProblem> checkPhysicsSettings(const PhysicsSettings& s) {
  for (const auto& i : kInfos) {
    const double v = value(s, i.setting);
    if (!std::isfinite(v) || v < i.min || v > i.max) {
      return PhysicsSettingsProblem{i.setting, v, i.min, i.max};
    }
  }
  return std::nullopt;
}

std::string text(const PhysicsSettingsProblem& p) {
  const auto& i = info(p.setting);
  return std::string("physics: ") + i.name + " = " + withUnit(p.value, i.unit) +
         " is outside its range [" + numberText(i.min) + ", " + withUnit(i.max, i.unit) + "]" +
         (i.integer ? " (a whole number)" : "");
}

std::optional<std::string> validate(const PhysicsSettings& s) {
  if (const auto p = checkPhysicsSettings(s)) return text(*p);
  return std::nullopt;
}

std::optional<PhysicsSettings> physicsPreset(std::string_view name) {
  if (name == "default") return PhysicsSettings{};
  if (name == "fine") return finePreset();
  if (name == "coarse") return coarsePreset();
  return std::nullopt;
}

std::span<const char* const> physicsPresetNames() { return kPresetNames; }

nlohmann::json toJson(const PhysicsSettings& s) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& i : kInfos) {
    if (i.integer) {
      j[i.key] = std::lround(value(s, i.setting));
    } else {
      j[i.key] = value(s, i.setting);
    }
  }
  return j;
}

PhysicsSettings physicsSettingsFromJson(const nlohmann::json& j, const PhysicsSettings& base) {
  if (!j.is_object()) throw std::invalid_argument("physics settings: expected a JSON object");
  PhysicsSettings s = base;
  for (const auto& [key, v] : j.items()) {
    const PhysicsSettingInfo* match = nullptr;
    for (const auto& i : kInfos) {
      if (key == i.key) match = &i;
    }
    if (!match) throw std::invalid_argument("physics settings: unknown key \"" + key + "\"");
    if (match->integer ? !v.is_number_integer() : !v.is_number()) {
      throw std::invalid_argument("physics settings: \"" + key + "\" must be " +
                                  (match->integer ? "a whole number" : "a number"));
    }
    const double got = v.get<double>();
    if (!(got >= match->min && got <= match->max)) {
      throw std::invalid_argument(
          text(PhysicsSettingsProblem{match->setting, got, match->min, match->max}) + " (key \"" +
          key + "\")");
    }
    setValue(s, match->setting, got);
  }
  return s;
}

}  // namespace ballcloth::device
