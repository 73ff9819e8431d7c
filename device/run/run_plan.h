// What a run does: spin the ball about the vertical (circle-based planning, docs/model.md section
// 6) or track a reference orbit (section 7), both turned into fingertip inputs through the fitted
// linear inverse u = (1/k) B^-1 Xcr(t) (model/spin_plan.h, model/input_plan.h) or, chosen by
// RunPlan::inverse, the exact inverse of the equilibrium map sampled over one period
// (model/exact_input_plan.h), which keeps large circles on target.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "model/exact_input_plan.h"
#include "model/input_plan.h"
#include "model/linear_map.h"
#include "model/orbit.h"
#include "model/params.h"

namespace ballcloth::device {

enum class PlanKind { kSpin, kOrbit };
// How the reference becomes fingertip inputs. JSON: "inverse": "linear" | "exact" (absent: linear).
enum class InverseKind { kLinear, kExact };

std::string_view toString(InverseKind k);
std::optional<InverseKind> inverseKindFromString(std::string_view s);

struct RunPlan {
  PlanKind kind = PlanKind::kSpin;
  double spinDegPerS = 30.0;  // spin: target rate about the vertical, >= 0
  double fHz = 0.5;           // spin: revolutions of the contact point per second; orbit: its f
  model::Orbit orbit;         // orbit: type, param, amplitude (its fHz is replaced by fHz above)
  InverseKind inverse = InverseKind::kLinear;
  int exactPoints = 256;  // exact: exact inverses per period (model::ExactPlanOptions::points)
};

// A message naming the bad value, or nothing.
std::optional<std::string> validate(const RunPlan& p);
nlohmann::json toJson(const RunPlan& p);
// Throws std::invalid_argument on a malformed object.
RunPlan runPlanFromJson(const nlohmann::json& j);

// A plan resolved against one fitted map: the reference and the input as functions of run time.
struct ResolvedPlan {
  bool ok = false;
  std::string error;  // why the plan cannot run (travel exceeded, bad input)
  RunPlan plan;
  model::Orbit reference;  // the spin's circle, or the orbit
  std::optional<model::InputPlan> input;
  double periodS = 0.0;  // the reference repeats after this
  std::optional<model::ExactPlanReport> exact;  // the exact plan's figures, for InverseKind::kExact

  Eigen::Vector2d referenceAt(double tS) const { return reference.at(tS); }
  Eigen::Vector2d inputAt(double tS) const { return input->inputAt(tS); }
};

// The geometry gives the ball radius of the spin plan and, for InverseKind::kExact, the
// equilibrium model the exact inverse solves.
ResolvedPlan resolvePlan(const RunPlan& plan, const model::LinearMap& map,
                         const model::Params& params, double zLimitMm);

}  // namespace ballcloth::device
