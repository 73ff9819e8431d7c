// What a run was asked to do, as plain data: spin the ball about the vertical at spinDegPerS, or
// track a reference orbit, at f, with the linear or the exact inverse. The run control
// (device/run/run_plan.h) validates and resolves it against a fitted map; a session records it in
// its manifest (session_manifest.h), so the recording layer needs this type without the run
// control above it.
//
// The defaults are the worked example of docs/model.md section 6: 10 deg/s at f = 0.5 Hz, which
// turns the ball 80 deg in four cycles and stays inside the travel and the fingers' speed.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>

#include "model/orbit.h"

namespace ballcloth::device {

// kExcite: the excitation input for identification (model/excitation.h); fHz is its base 0.1 Hz.
enum class PlanKind { kSpin, kOrbit, kExcite };
// How the reference becomes fingertip inputs. JSON: "inverse": "linear" | "exact" (absent: linear).
enum class InverseKind { kLinear, kExact };

std::string_view toString(InverseKind k);
std::optional<InverseKind> inverseKindFromString(std::string_view s);

inline constexpr double kDefaultSpinDegPerS = 10.0;
inline constexpr double kDefaultSpinFHz = 0.5;
inline constexpr int kDefaultSpinCycles = 4;

struct RunPlan {
  PlanKind kind = PlanKind::kSpin;
  double spinDegPerS = kDefaultSpinDegPerS;  // spin: target rate about the vertical, >= 0
  double fHz = kDefaultSpinFHz;  // spin: revolutions of the contact point per second; orbit: its f
  model::Orbit orbit;            // orbit: type, param, amplitude (its fHz is replaced by fHz above)
  InverseKind inverse = InverseKind::kLinear;
  int exactPoints = 256;  // exact: exact inverses per period (model::ExactPlanOptions::points)

  friend bool operator==(const RunPlan&, const RunPlan&) = default;
};

// {"f_hz", "kind": "spin"|"orbit"|"excite", "spin_deg_s" | "orbit", "param", "amplitude_mm", "inverse",
// "exact_points" (exact only)}.
nlohmann::json toJson(const RunPlan& p);
// Throws std::invalid_argument naming the field on a malformed object.
RunPlan runPlanFromJson(const nlohmann::json& j);

}  // namespace ballcloth::device
