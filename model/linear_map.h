// The fitted linear map Xc0 = k B u and its inverse u = (1/k) B^-1 Xc (docs/model.md section 4).
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <functional>
#include <string>
#include <vector>

#include "model/params.h"

namespace ballcloth::model {

struct LinearMap {
  double k = 0.0;
  Eigen::Matrix2d B = Eigen::Matrix2d::Identity();  // unit-norm columns

  Eigen::Vector2d forward(const Eigen::Vector2d& u) const { return k * (B * u); }
  // (1/k) B^-1 Xc; B is invertible for any fitted map (its columns are far from parallel).
  Eigen::Vector2d inverse(const Eigen::Vector2d& Xc) const { return B.inverse() * Xc / k; }

  friend bool operator==(const LinearMap&, const LinearMap&) = default;
};

enum class FitStatus {
  kOk,
  kInvalidParams,  // Params failed validate(); error says which value
  kInvalidGrid,    // Grid failed validate()
  kTooFewSolved,   // too few grid inputs have an equilibrium to fit k and B
  kSolverFailed,   // Levenberg-Marquardt found no usable solution
  kCancelled,      // the progress callback asked to stop
};

struct LinearFit {
  bool ok = false;
  FitStatus status = FitStatus::kInvalidParams;
  std::string error;  // English, for the CLI; empty when ok
  LinearMap map;
  double rmseMm = 0.0;  // sqrt(mean |Xc0 - k B u|^2) over solved inputs
  int inputs = 0;       // grid size, 121 for the bench grid
  int solved = 0;       // inputs with an equilibrium
  double seconds = 0.0;
};

// Where a running fit is. Grid inputs are solved one by one (solved counts inputs done, with or
// without an equilibrium; total is the grid size), then k and B are fitted (one call on entering
// the stage, one per Levenberg-Marquardt iteration, solved = total).
enum class FitStage { kSolvingGrid, kFittingMap };

struct FitProgress {
  FitStage stage = FitStage::kSolvingGrid;
  int solved = 0;
  int total = 0;
};

// Called on the fitting thread after every grid input and every LM iteration; returning false
// cancels the fit, which then returns status kCancelled (ok = false) at once.
using FitProgressCallback = std::function<bool(const FitProgress&)>;

// Solves the equilibrium over the grid by continuation and fits k, B by Levenberg-Marquardt
// (Ceres). The callback is optional; it costs one call per input (~20 us of solving each).
LinearFit fitLinearMap(const Params& p, const Grid& g = {},
                       const FitProgressCallback& progress = {});

// Fits k, B by the same Levenberg-Marquardt to contact points found elsewhere (a physics bench's
// settled points): Xc[i] at input u[i]. inputs is the grid size they came from (solved =
// u.size(), the points that have one); the progress callback sees the kFittingMap stage only. A
// fit of mismatched lists fails with kInvalidGrid, of too few or collinear inputs with
// kTooFewSolved.
LinearFit fitLinearMapToPoints(const std::vector<Eigen::Vector2d>& u,
                               const std::vector<Eigen::Vector2d>& Xc, int inputs,
                               const FitProgressCallback& progress = {});

}  // namespace ballcloth::model
