// The fitted linear map Xc0 = k B u and its inverse u = (1/k) B^-1 Xc (docs/model.md section 4).
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <string>

#include "model/params.h"

namespace ballcloth::model {

struct LinearMap {
  double k = 0.0;
  Eigen::Matrix2d B = Eigen::Matrix2d::Identity();  // unit-norm columns

  Eigen::Vector2d forward(const Eigen::Vector2d& u) const { return k * (B * u); }
  // (1/k) B^-1 Xc; B is invertible for any fitted map (its columns are far from parallel).
  Eigen::Vector2d inverse(const Eigen::Vector2d& Xc) const { return B.inverse() * Xc / k; }
};

struct LinearFit {
  bool ok = false;
  std::string error;
  LinearMap map;
  double rmseMm = 0.0;  // sqrt(mean |Xc0 - k B u|^2) over solved inputs
  int inputs = 0;       // grid size, 121 for the bench grid
  int solved = 0;       // inputs with an equilibrium
  double seconds = 0.0;
};

// Solves the equilibrium over the grid by continuation and fits k, B by Levenberg-Marquardt
// (Ceres).
LinearFit fitLinearMap(const Params& p, const Grid& g = {});

}  // namespace ballcloth::model
