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

struct ExactInverse {
  bool ok = false;
  std::string error;                 // why not, when !ok
  Eigen::Vector2d u{0, 0};           // the input found (z1, z2), mm; when !ok the last one tried
  Eigen::Vector2d XcAchieved{0, 0};  // Xc0(u), mm
  int iterations = 0;                // Newton iterations
  Equilibrium equilibrium;           // the full equilibrium at u
};

ExactInverse exactInverse(const EquilibriumSolver& solver, const LinearMap& start,
                          const Eigen::Vector2d& Xc, const ExactInverseOptions& options = {});

}  // namespace ballcloth::model
