// PhysicsSettings: the knobs of the physics bench (MuJoCo's ball on a particle-lattice cloth,
// physics_model_xml.h, physics_ball.h), each with its default and its range.
//
// The defaults were chosen by measurement (docs/model.md, "The physics bench": the convergence
// study says what each figure does when a setting is halved): the coarsest lattice, the longest
// step and the fewest solver iterations that keep the statics within a few tenths of a millimetre
// of the converged ones and run faster than real time on one core. The ball's mass comes from
// model::Params (M); its moment of inertia is ballInertiaFactor M R^2 (0.4: a solid sphere,
// I = 36 kg mm^2 for the bench's 0.1 kg, R = 30 mm ball).
//
// A physics bench is a model, not data: nothing here is fitted to a measurement of the real bench.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>

namespace ballcloth::device {

struct PhysicsSettings {
  // The lattice: steps from the cloth's centroid to a corner (spacing h = A / (√3 n)) and the
  // member shells that join its nodes (1: neighbours h apart; 2: also √3 h; 3: also √7 h; up to
  // 6: √13 h, √19 h, √21 h; cloth_lattice.h).
  int latticeDivisions = 6;
  int memberShells = 6;
  // Integration and the constraint solver (MuJoCo's CG: at most solverIterations, fewer when the
  // relative improvement falls below solverTolerance).
  double timestepS = 0.001;
  int solverIterations = 100;
  double solverTolerance = 1e-6;
  // Ball-cloth contact: Coulomb friction (the paper's static value; MuJoCo has one coefficient,
  // no static/dynamic split) and torsional friction, the torque per unit normal force that resists
  // the ball twisting on one node (a length, mm). Its default is that of a uniformly pressed disc,
  // (2/3) mu rho, the size of a node's share of the cloth, rho = sqrt(sqrt(3) / (2 pi)) h = 0.525 h
  // (7.6 mm at the default lattice): nothing measured it on the bench.
  double slidingFriction = 0.24;
  double torsionalFrictionMm = 1.2;
  // The cloth: total mass (shared by the nodes), each free node's air drag and the armature of its
  // joints (inertia without weight, which keeps the light nodes' soft constraints stiff).
  double clothMassKg = 0.002;
  double nodeDampingNsPerM = 0.002;
  double nodeArmatureKg = 0.0002;
  // Stiffness of the members' length limits and of the contacts: MuJoCo's solref time constant
  // (never below two steps: MuJoCo raises it to 2 timestepS) and solimp impedance.
  double constraintTimeConstantS = 0.001;
  double constraintImpedance = 0.995;
  // The ball: I = ballInertiaFactor M R^2 (0.4 solid, 2/3 a thin shell).
  double ballInertiaFactor = 0.4;
  // Settling only (PhysicsBall::settle()): damping at this rate, per second, on the ball (alpha M
  // on its translation, alpha I on its rotation) and on every node (alpha times its mass and
  // armature); it slows the motion, it does not move the equilibrium.
  double settleDampingPerS = 20.0;

  friend bool operator==(const PhysicsSettings&, const PhysicsSettings&) = default;
};

enum class PhysicsSetting {
  kLatticeDivisions,
  kMemberShells,
  kTimestep,
  kSolverIterations,
  kSolverTolerance,
  kSlidingFriction,
  kTorsionalFriction,
  kClothMass,
  kNodeDamping,
  kNodeArmature,
  kConstraintTimeConstant,
  kConstraintImpedance,
  kBallInertiaFactor,
  kSettleDamping,
};

// One setting's name in JSON (snake_case), in English, its unit ("" when none) and its range.
struct PhysicsSettingInfo {
  PhysicsSetting setting;
  const char* key;
  const char* name;
  const char* unit;
  double min;
  double max;
  bool integer;
};

// Every setting, in the order of PhysicsSettings.
std::span<const PhysicsSettingInfo> physicsSettingInfos();
const PhysicsSettingInfo& info(PhysicsSetting s);
double value(const PhysicsSettings& s, PhysicsSetting which);
// Sets the value (an integer setting is rounded); no range check: checkPhysicsSettings() does it.
void setValue(PhysicsSettings& s, PhysicsSetting which, double v);

// A setting outside its range (or not finite, or not whole where it must be), as data, so a front
// end can word it in its own language.
struct PhysicsSettingsProblem {
  PhysicsSetting setting = PhysicsSetting::kLatticeDivisions;
  double value = 0.0;
  double min = 0.0;
  double max = 0.0;

  friend bool operator==(const PhysicsSettingsProblem&, const PhysicsSettingsProblem&) = default;
};

// The first setting out of range, in the order of physicsSettingInfos(); nothing when all are
// usable.
std::optional<PhysicsSettingsProblem> checkPhysicsSettings(const PhysicsSettings& s);
// E.g. "physics: timestep = 0.1 s is outside its range [5e-05, 0.002] s".
std::string text(const PhysicsSettingsProblem& p);
std::optional<std::string> validate(const PhysicsSettings& s);

// The presets: "default" (real time on one core), "fine" (offline: finer lattice, shorter step,
// more iterations) and "coarse" (fastest). A setting's convergence is measured against "fine".
std::optional<PhysicsSettings> physicsPreset(std::string_view name);
std::span<const char* const> physicsPresetNames();

// JSON with the keys of physicsSettingInfos(). fromJson starts from base and overrides the keys
// present; it throws std::invalid_argument naming the field for a wrong type, an unknown key or a
// value out of range.
nlohmann::json toJson(const PhysicsSettings& s);
PhysicsSettings physicsSettingsFromJson(const nlohmann::json& j, const PhysicsSettings& base = {});

}  // namespace ballcloth::device
