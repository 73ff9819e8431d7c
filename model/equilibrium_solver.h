// Solves the forward problem Xc0(u) = argmin zG subject to G(q) = 0 (docs/model.md section 3).
//
// Method (model/reduced_equilibrium.h): the constraints are eliminated for the contact point Xc,
// each Xc giving l_i = |X_i - Xc| and the ball centre xG from the 3x3 system L_i(xG) = l_i; zG(Xc)
// is then minimised by Newton's method with its exact gradient and Hessian (implicit function
// theorem, strand Hessians by ceres::Jet) and an Armijo line search in which every trial point is
// feasible. A result is kOk only when the step has converged (< 1e-9 mm), all nine residuals are
// below 1e-9 mm, every strand is taut (positive tension), every wrap angle is >= 0 and the Hessian
// on the constraint manifold is positive definite (a strict minimum, not just a stationary point).
// Iterations are allocation-free; only the result's curves and a failure's English reason
// allocate.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "model/equilibrium.h"
#include "model/params.h"

namespace ballcloth::model {

class EquilibriumSolver {
 public:
  explicit EquilibriumSolver(const Params& p);

  const Params& params() const { return params_; }

  // Cold solve from the symmetric start.
  Equilibrium solve(const Eigen::Vector2d& u) const;
  // Warm start from a nearby solution (slider drags, continuation over a grid). Falls back to a
  // cold solve when the warm start does not converge.
  Equilibrium solve(const Eigen::Vector2d& u, const Equilibrium& warm) const;

  // dXc0/du (2x2) at an ok equilibrium of this solver's params, by implicit differentiation of the
  // optimality condition; nothing when eq is not ok or its state has become degenerate.
  std::optional<Eigen::Matrix2d> inputJacobian(const Equilibrium& eq) const;

 private:
  Params params_;
};

}  // namespace ballcloth::model
