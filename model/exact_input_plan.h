// The anchor input for a reference orbit through the exact inverse of the equilibrium map
// (model/exact_inverse.h) instead of the linear u = (1/k) B^-1 Xcr: where |Xcr| leaves the ~10 mm
// in which the linear map holds (docs/model.md section 4), the linear input draws a different
// orbit, and a spin plan (section 6) spins at a different rate.
//
// Method: u_i = exactInverse(Xcr(t_i)) at N equally spaced t_i over one period T, each Newton
// solve started from the previous point's equilibrium; u(t) is the periodic cubic spline through
// the u_i (model/periodic_spline.h). The interpolation is checked against exactInverse at the N
// interval midpoints: |u_spline - u_exact| and the contact point it gives, |Xc0(u_spline) - Xcr|.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "model/exact_inverse.h"
#include "model/input_plan.h"
#include "model/linear_map.h"
#include "model/orbit.h"
#include "model/params.h"

namespace ballcloth::model {

struct ExactPlanOptions {
  int points = 256;  // N, exact inverses per period, 8..65536
  ExactInverseOptions inverse;
  // The plan fails when the spline's contact point misses Xcr by more than this at a midpoint.
  double maxContactErrorMm = 0.01;
};

enum class ExactPlanStatus {
  kOk,
  kInvalidInput,     // bad orbit, map, params, limit or options: error says which
  kNotPeriodic,      // the orbit never repeats (an irrational Lissajous ratio)
  kInverseFailed,    // no exact inverse at failedTS (Xcr = failedXcMm): inverse says why
  kInterpolationOff, // the spline misses Xcr by report.maxContactErrorMm: use more points
};

struct ExactPlanReport {
  int points = 0;
  int newtonIterations = 0;           // over all nodes and midpoints
  double maxInputErrorMm = 0.0;       // max |u_spline - u_exact| at the midpoints
  double maxContactErrorMm = 0.0;     // max |Xc0(u_spline) - Xcr| at the midpoints
  double linearContactErrorMm = 0.0;  // max |Xc0(u_linear) - Xcr| at the nodes, for comparison
  double peakSpeedMmPerS = 0.0;       // max |dz_i/dt| of the spline (the hand limits it)
  double seconds = 0.0;               // wall time of the planning
};

struct ExactPlan {
  bool ok = false;
  ExactPlanStatus status = ExactPlanStatus::kInvalidInput;
  std::string error;  // English, when !ok
  double failedTS = 0.0;
  Eigen::Vector2d failedXcMm{0, 0};
  ExactInverse inverse;  // kInverseFailed: the failed solve
  ExactPlanReport report;
  std::optional<InputPlan> plan;  // when ok; its travel check may still fail (plan->fits())
};

ExactPlan planExactInput(const Orbit& orbit, const LinearMap& map, const Params& params,
                         double zLimitMm = 20.0, const ExactPlanOptions& options = {});

}  // namespace ballcloth::model
