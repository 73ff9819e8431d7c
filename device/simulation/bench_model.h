// BenchModel: what a simulated bench does differently from the model the planner believes
// (docs/model.md, "The simulated bench"). Each ingredient has a physical name and can be set on its
// own; the defaults are the ideal bench, on which the simulation is the planner's own model.
//
//   rollEfficiency  micro-slip about the horizontal axes: the ball's horizontal rotation is this
//                   fraction of what the contact point's motion implies, so the dead-reckoned
//                   contact point comes out smaller than the real one;
//   spinEfficiency  the ball's spin about the vertical is this fraction of the spin that the
//   rolling
//                   it really makes implies (the rolling constraint applied to its reduced
//                   rolling);
//   a, A, R         the bench's real geometry where it differs from the planner's (mm);
//   servoLagS       first-order lag of each fingertip behind its command (time constant, s);
//   backlashMm      dead band of the fingertip drive: reversing the command moves nothing until the
//                   command has travelled this far back (mm);
//   gyroNoiseDps, gyroBiasDps, accNoiseG, imuRateHz  the IMU in the ball (its resolution and
//                   its drifting on-board angles are the WitMotion's always: ball_simulator.h).
//   plant, physics  which plant moves the ball: the quasi-static model (with the efficiencies
//                   above) or the physics bench (MuJoCo's ball on a lattice cloth with these
//                   settings, physics_plant.h), on which spin and roll losses emerge from the
//                   contact: its efficiencies must stay 1. Servo lag, backlash and the IMU apply to
//                   either plant.
//
// The "paper" preset is a calibrated model, not data: its values are chosen so that the open-loop
// method on this simulation lands near the losses the paper measured on its bench. The "physics"
// preset is a model too, not data: the physics bench at its default settings with ideal servos and
// IMU, tuned to nothing measured.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "device/simulation/imu_model.h"
#include "device/simulation/physics_settings.h"
#include "model/params.h"

namespace ballcloth::device {

enum class PlantKind { kQuasiStatic, kPhysics };

// "quasi_static", "physics"; plantKindFromText() gives nothing for any other text.
const char* text(PlantKind k);
std::optional<PlantKind> plantKindFromText(std::string_view s);

struct BenchModel {
  double rollEfficiency = 1.0;  // (0, 1]
  double spinEfficiency = 1.0;  // (0, 1]
  std::optional<double> a;      // mm; unset: the planner's
  std::optional<double> A;
  std::optional<double> R;
  double servoLagS = 0.0;   // >= 0
  double backlashMm = 0.0;  // >= 0
  double gyroNoiseDps = 0.0;
  Eigen::Vector3d gyroBiasDps{0, 0, 0};
  double accNoiseG = 0.0;  // accelerometer white noise per axis, g, [0, 1]
  double imuRateHz = 50.0;  // (0, 1000]
  PlantKind plant = PlantKind::kQuasiStatic;
  PhysicsSettings physics;       // read by the physics plant only
  std::string preset = "ideal";  // the preset it started from, "+overrides" when changed since

  friend bool operator==(const BenchModel&, const BenchModel&) = default;
};

// The names benchPreset() knows, in the order --help lists them.
std::vector<std::string> benchPresetNames();
// The named preset, or nothing for an unknown name.
std::optional<BenchModel> benchPreset(std::string_view name);

// A message naming the offending value, or nothing.
std::optional<std::string> validate(const BenchModel& b);

// The bench's own geometry: the planner's params with a, A, R replaced where the bench sets them.
model::Params benchParams(const model::Params& planner, const BenchModel& b);

// Sets what the bench model says about the ball and its IMU: spin and roll efficiency, gyro noise
// and bias, accelerometer noise (the IMU rate is the caller's to set).
void applyToImu(const BenchModel& b, ImuModel& imu);

// JSON with the option names (roll_efficiency, spin_efficiency, a, A, R, servo_lag_s, backlash_mm,
// noise_dps, gyro_bias_dps [x, y, z], acc_noise_g, imu_rate_hz, preset; for the physics plant
// also plant and physics, an object with the keys of physicsSettingInfos()). fromJson starts from
// `base` (usually a preset, or the file's own "preset" key) and overrides the keys present; it
// throws std::invalid_argument naming the field for a wrong type, an unknown key or a value out of
// range.
nlohmann::json toJson(const BenchModel& b);
BenchModel benchModelFromJson(const nlohmann::json& j, const BenchModel& base = {});
// Reads a bench model file over `base`; throws std::runtime_error naming the file and the field.
BenchModel loadBenchModel(const std::string& path, const BenchModel& base = {});

}  // namespace ballcloth::device
