// The exact inverse of the equilibrium map (docs/model.md section 4, beyond the paper): the input u
// whose equilibrium contact point Xc0(u) is a desired Xc, by Newton's method on Xc0(u) - Xc with
// the Jacobian dXc0/du from implicit differentiation (EquilibriumSolver::inputJacobian), each
// equilibrium warm-started from the previous one, and a backtracking line search on |Xc0(u) - Xc|.
// The start is the linear inverse u = (1/k) B^-1 Xc.
#pragma once

#include <Eigen/Core>
#include <string>

#include "model/equilibrium.h"
#include "model/equilibrium_solver.h"
#include "model/linear_map.h"

namespace ballcloth::model {

struct ExactInverseOptions {
  double toleranceMm = 1e-9;  // |Xc0(u) - Xc| at which Newton stops
  int maxIterations = 30;
};

enum class ExactInverseStatus {
  kOk,
  kNotFinite,        // the target Xc is not finite
  kBadStart,         // the linear map is degenerate, or the start equilibrium is not solved
  kNoEquilibrium,    // none near the linear inverse; equilibrium.why says why
  kSingular,         // dXc0/du is singular at u
  kOutOfReach,       // no step gets closer: the closest equilibrium is missMm off
  kNoConvergence,    // maxIterations used, missMm off
};

struct ExactInverse {
  bool ok = false;
  ExactInverseStatus status = ExactInverseStatus::kNotFinite;
  std::string error;                 // why not, when !ok (English)
  double missMm = 0.0;               // |Xc0(u) - Xc| at the end
  Eigen::Vector2d u{0, 0};           // the input found (z1, z2), mm; when !ok the last one tried
  Eigen::Vector2d XcAchieved{0, 0};  // Xc0(u), mm
  int iterations = 0;                // Newton iterations
  Equilibrium equilibrium;           // the full equilibrium at u
};

ExactInverse exactInverse(const EquilibriumSolver& solver, const LinearMap& start,
                          const Eigen::Vector2d& Xc, const ExactInverseOptions& options = {});

// The same Newton iteration started from a solved equilibrium near the answer (the previous point
// of a path, for instance) instead of the linear inverse: its first step uses the Jacobian there,
// so a path of close targets costs one or two equilibrium solves per point. `from` must be ok.
ExactInverse exactInverseFrom(const EquilibriumSolver& solver, const Equilibrium& from,
                              const Eigen::Vector2d& Xc, const ExactInverseOptions& options = {});

}  // namespace ballcloth::model
