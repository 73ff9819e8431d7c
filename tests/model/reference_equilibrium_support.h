// An independent solution of the static equilibrium for the tests (docs/model.md sections 2-3). It
// shares no code with model/reduced_equilibrium: for each contact point Xc the six equations
// G_{i+3}, G_{i+6} are solved in their printed form for (xG, gamma) by Ceres with bounds
// 0 <= gamma_i <= pi, and zG(Xc) is minimised by Nelder-Mead, which uses function values only.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "model/params.h"

namespace ballcloth::model::testing {

struct ReferenceShape {
  bool ok = false;
  Eigen::Vector3d xG{0, 0, 0};
  Eigen::Vector3d gamma{0, 0, 0};
  double maxResidualMm = 0.0;
};

// (xG, gamma) at contact point Xc for input u, from a start (xG, gamma) near the answer.
ReferenceShape referenceShape(const Params& p, const Eigen::Vector2d& u, const Eigen::Vector2d& Xc,
                              const Eigen::Vector3d& xGStart, const Eigen::Vector3d& gammaStart);

struct ReferenceMinimum {
  bool ok = false;
  Eigen::Vector2d Xc{0, 0};
  ReferenceShape shape;
  int evaluations = 0;
};

// Minimises zG over Xc by Nelder-Mead from a simplex of size simplexMm around XcStart. The inner
// solves start from xGStart (default: a straight-strand guess below the anchors' centroid) and then
// from the last solved point. Where the anchors stand inside the ball's silhouette (a/sqrt(3) < R)
// the inner system has several solutions and the start picks the branch.
ReferenceMinimum referenceMinimum(const Params& p, const Eigen::Vector2d& u,
                                  const Eigen::Vector2d& XcStart, double simplexMm,
                                  const std::optional<Eigen::Vector3d>& xGStart = std::nullopt);

}  // namespace ballcloth::model::testing
