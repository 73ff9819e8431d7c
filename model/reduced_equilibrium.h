// The equilibrium problem of docs/model.md section 3 reduced to the contact point Xc, shared by
// EquilibriumSolver and its input sensitivity.
//
// For a given Xc the cloth lengths l_i = |X_i - Xc| are known, and the ball centre xG solves the
// 3x3 system L_i(x_i - xG) = l_i (model/cloth_constraints.h), which restores G_1..G_9 = 0. The
// height zG(Xc) of that solution is the reduced objective. With T the matrix whose rows are the
// strand tangents t_i and n_i = (X_i - Xc) / l_i (rows of N), the implicit function theorem gives
//
//   dxG/dXc = S = T^-1 N,   lambda = T^-T e_z  (strand tensions over M g),
//   g = dzG/dXc = N^T lambda,
//   H = d2zG/dXc2 = -sum_i lambda_i (I - n_i n_i^T) / l_i + S^T (sum_i lambda_i H_i) S,
//
// H_i = dt_i/dr the Hessian of strand i's length. g = 0 is the KKT condition of the constrained
// minimum and H is the Hessian of the Lagrangian on the constraint manifold: a minimum needs it
// positive definite. Everything here is fixed-size and allocation-free.
#pragma once

#include <Eigen/Core>
#include <array>

#include "model/params.h"

namespace ballcloth::model {

// Anchors in the base frame and in the cloth for one input u, and the ball radius.
struct StrandGeometry {
  std::array<Eigen::Vector3d, 3> x;
  std::array<Eigen::Vector2d, 3> X;
  double R = 0.0;

  static StrandGeometry make(const Params& p, const Eigen::Vector2d& u);
};

enum class ReducedFailure {
  kNone,
  kAnchorInsideBall,   // some d_i <= R on the way
  kAnchorAboveCentre,  // some h_i = 0: the strand's plane is undefined
  kLengthsUnmet,       // no xG makes L_i(xG) = l_i from this start
  kSingular,           // the strand tangents are coplanar (T singular)
  kNonFinite,
};

struct ReducedState {
  Eigen::Vector2d Xc = Eigen::Vector2d::Zero();
  Eigen::Vector3d xG = Eigen::Vector3d::Zero();
  Eigen::Vector3d l = Eigen::Vector3d::Zero();
  Eigen::Matrix3d T = Eigen::Matrix3d::Zero();  // rows t_i
  Eigen::Matrix3d Tinv = Eigen::Matrix3d::Zero();
  Eigen::Matrix<double, 3, 2> N = Eigen::Matrix<double, 3, 2>::Zero();  // rows n_i
  std::array<Eigen::Matrix3d, 3> strandHessian{};                       // H_i = dt_i/dr
  Eigen::Vector3d lambda = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 3, 2> S = Eigen::Matrix<double, 3, 2>::Zero();
  Eigen::Vector2d g = Eigen::Vector2d::Zero();
  Eigen::Matrix2d H = Eigen::Matrix2d::Zero();
  double innerResidualMm = 0.0;  // max |L_i - l_i| after the inner solve
  int innerIterations = 0;
};

// Solves L_i(x_i - xG) = l_i for xG by damped Newton from xG (updated in place).
ReducedFailure solveBallCentre(const StrandGeometry& geo, const Eigen::Vector3d& l,
                               Eigen::Vector3d& xG, double* residualMm, int* iterations);

// Restores xG for contact point Xc (starting from xGGuess): fills Xc, l, N, xG and the inner
// solve's figures of s, which is all a line search needs.
ReducedFailure restoreBallCentre(const StrandGeometry& geo, const Eigen::Vector2d& Xc,
                                 const Eigen::Vector3d& xGGuess, ReducedState& s);
// Fills T, the strand Hessians, lambda, S, g and H of a restored state.
ReducedFailure computeDerivatives(const StrandGeometry& geo, ReducedState& s);
// Both of the above.
ReducedFailure evaluateReduced(const StrandGeometry& geo, const Eigen::Vector2d& Xc,
                               const Eigen::Vector3d& xGGuess, ReducedState& s);

// The ball centre directly below the anchors' centroid whose strands, from Xc = 0, have the cloth's
// total length: a start for the inner solve when no nearby solution is known.
Eigen::Vector3d symmetricBallCentre(const StrandGeometry& geo, const Eigen::Vector3d& l);

// dXc0/du at an equilibrium state s (g = 0): -H^-1 dg/du with xG following u at fixed Xc.
Eigen::Matrix2d inputSensitivity(const ReducedState& s);

// First-order prediction of the equilibrium (Xc, xG) at input u + du from the state s at u, given
// dXc0/du there (the predictor of continuation in u).
void predictAlongInput(const ReducedState& s, const Eigen::Matrix2d& dXcdu,
                       const Eigen::Vector2d& du, Eigen::Vector2d& Xc, Eigen::Vector3d& xG);

const char* describe(ReducedFailure f);

}  // namespace ballcloth::model
