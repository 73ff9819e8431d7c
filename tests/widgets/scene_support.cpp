#include "scene_support.h"

#include <gtest/gtest.h>

#include "model/equilibrium_solver.h"

namespace ballcloth::widgets::testing {

model::Params benchParams() { return model::Params{}; }

model::Equilibrium solvedEquilibrium(const Eigen::Vector2d& u) {
  const model::EquilibriumSolver solver(benchParams());
  model::Equilibrium eq = solver.solve(u);
  if (!eq.ok()) ADD_FAILURE() << "no equilibrium at u = " << u.transpose() << ": " << eq.reason;
  return eq;
}

}  // namespace ballcloth::widgets::testing
