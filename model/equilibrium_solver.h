// Solves the forward problem Xc0(u) = argmin zG subject to G(q) = 0 (docs/model.md section 3).
#pragma once

#include <Eigen/Core>

#include "model/equilibrium.h"
#include "model/params.h"

namespace ballcloth::model {

class EquilibriumSolver {
 public:
  explicit EquilibriumSolver(const Params& p);

  const Params& params() const { return params_; }

  // Cold solve from the symmetric start.
  Equilibrium solve(const Eigen::Vector2d& u) const;
  // Warm start from a nearby solution (slider drags, continuation over a grid). Falls back to a cold
  // solve when the warm start does not converge.
  Equilibrium solve(const Eigen::Vector2d& u, const Equilibrium& warm) const;

 private:
  Params params_;
};

}  // namespace ballcloth::model
