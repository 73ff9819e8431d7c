// What a run does: spin the ball about the vertical (circle-based planning, docs/model.md section
// 6) or track a reference orbit (section 7), both turned into fingertip inputs through the fitted
// linear inverse u = (1/k) B^-1 Xcr(t) (model/spin_plan.h, model/input_plan.h) or, chosen by
// RunPlan::inverse, the exact inverse of the equilibrium map sampled over one period
// (model/exact_input_plan.h), which keeps large circles on target. The excitation plan (kExcite)
// drives the fingers directly with model/excitation.h, for identification; its reference is the
// map's image of its input. The plan itself (RunPlan, its defaults and JSON) is data a session
// records: device/recording/session_plan.h.
//
// An identified model (identified_model.h, docs/model.md section 11) pre-compensates a spin or an
// orbit: the plan is made with its k and B, a spin is planned for target / spin efficiency, and
// the input runs ahead of the reference by the phase a first-order lag tau takes at f,
// atan(2 pi f tau) / (2 pi f). The lead stays in force when a feedback loop runs the input
// (RunController evaluates the loop's input that far ahead too), and the loop is told the lag and
// the lead (ResolvedPlan::lagS, inputAdvanceS), so that the orbit learning's law knows the plant it
// learns on.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "device/recording/session_plan.h"
#include "device/run/identified_model.h"
#include "model/exact_input_plan.h"
#include "model/excitation.h"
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
  double periodS = 0.0;                         // the reference repeats after this
  std::optional<model::ExactPlanReport> exact;  // the exact plan's figures, for InverseKind::kExact
  std::optional<model::Excitation> excitation;  // PlanKind::kExcite: the input, instead of `input`
  model::LinearMap map;                         // the map the plan was resolved against
  // With an identified model: how far the input runs ahead of the reference (s), and the spin the
  // circle was planned for (the target over the spin efficiency); without, 0 and the target.
  double inputAdvanceS = 0.0;
  double plannedSpinDegPerS = 0.0;
  // The identified servo lag the lead compensates, s; 0 without an identified model.
  double lagS = 0.0;

  Eigen::Vector2d referenceAt(double tS) const {
    return excitation ? map.forward(excitation->inputAt(tS)) : reference.at(tS);
  }
  Eigen::Vector2d inputAt(double tS) const {
    return excitation ? excitation->inputAt(tS) : input->inputAt(tS + inputAdvanceS);
  }
};

// The spin request of a plan (its rate and f) on one fitted map and geometry.
model::SpinRequest spinRequest(const RunPlan& plan, const model::LinearMap& map,
                               const model::Params& params, double zLimitMm);

// The geometry gives the ball radius of the spin plan and, for InverseKind::kExact, the
// equilibrium model the exact inverse solves.
ResolvedPlan resolvePlan(const RunPlan& plan, const model::LinearMap& map,
                         const model::Params& params, double zLimitMm);

// The plan an identified model runs in place of this one (see above): a spin asks for its target
// over the spin efficiency; an orbit or an excitation is unchanged. The resolvePlan() below
// resolves exactly this plan on identified.map, so a front end that shows what a run will do plans
// spinRequest(compensatedPlan(plan, identified), identified.map, ...) and sees the same circle, P
// and travel check.
RunPlan compensatedPlan(const RunPlan& plan, const IdentifiedModel& identified);

// The same plan pre-compensated with an identified model (see above). An excitation plan is not
// compensated: it is what identification measures.
ResolvedPlan resolvePlan(const RunPlan& plan, const IdentifiedModel& identified,
                         const model::Params& params, double zLimitMm);

// atan(2 pi f tau) / (2 pi f): the time by which a sinusoid at f must lead to come out of a
// first-order lag tau in phase.
double lagAdvanceS(double fHz, double tauS);

}  // namespace ballcloth::device
