// What a run does: spin the ball about the vertical (circle-based planning, docs/model.md section
// 6) or track a reference orbit (section 7), both turned into fingertip inputs through the fitted
// linear inverse u = (1/k) B^-1 Xcr(t) (model/spin_plan.h, model/input_plan.h) or, chosen by
// RunPlan::inverse, the exact inverse of the equilibrium map sampled over one period
// (model/exact_input_plan.h), which keeps large circles on target. The plan itself (RunPlan, its
// defaults and JSON) is data a session records: device/recording/session_plan.h.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "device/recording/session_plan.h"
#include "model/exact_input_plan.h"
#include "model/input_plan.h"
#include "model/linear_map.h"
#include "model/orbit.h"
#include "model/params.h"
#include "model/spin_plan.h"

namespace ballcloth::device {

// A message naming the bad value, or nothing.
std::optional<std::string> validate(const RunPlan& p);

// A plan resolved against one fitted map: the reference and the input as functions of run time.
struct ResolvedPlan {
  bool ok = false;
  std::string error;  // why the plan cannot run (travel exceeded, bad input), in English
  // The spin's finger amplitude beyond the travel, as data for a front end to word in its language.
  std::optional<model::SpinWarning> travel;
  RunPlan plan;
  model::Orbit reference;  // the spin's circle, or the orbit
  std::optional<model::InputPlan> input;
  double periodS = 0.0;  // the reference repeats after this
  std::optional<model::ExactPlanReport> exact;  // the exact plan's figures, for InverseKind::kExact

  Eigen::Vector2d referenceAt(double tS) const { return reference.at(tS); }
  Eigen::Vector2d inputAt(double tS) const { return input->inputAt(tS); }
};

// The spin request of a plan (its rate and f) on one fitted map and geometry.
model::SpinRequest spinRequest(const RunPlan& plan, const model::LinearMap& map,
                               const model::Params& params, double zLimitMm);

// The geometry gives the ball radius of the spin plan and, for InverseKind::kExact, the
// equilibrium model the exact inverse solves.
ResolvedPlan resolvePlan(const RunPlan& plan, const model::LinearMap& map,
                         const model::Params& params, double zLimitMm);

}  // namespace ballcloth::device
