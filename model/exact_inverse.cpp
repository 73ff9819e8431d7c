#include "model/exact_inverse.h"

#include <Eigen/LU>
#include <cmath>

#include "model/number_text.h"

namespace ballcloth::model {
namespace {

constexpr int kMaxBacktracks = 20;
constexpr int kMaxStartHalvings = 20;

std::string point(const Eigen::Vector2d& v) {
  return "(" + numberText(v[0]) + ", " + numberText(v[1]) + ") mm";
}

// Newton on Xc0(u) - Xc from a solved equilibrium e at u, with a backtracking line search.
ExactInverse newton(const EquilibriumSolver& solver, Eigen::Vector2d u, Equilibrium e,
                    const Eigen::Vector2d& Xc, const ExactInverseOptions& options) {
  ExactInverse out;
  double miss = (e.Xc - Xc).norm();
  for (int it = 0;; ++it) {
    out.iterations = it;
    out.u = u;
    out.XcAchieved = e.Xc;
    out.equilibrium = e;
    out.missMm = miss;
    if (miss <= options.toleranceMm) {
      out.ok = true;
      out.status = ExactInverseStatus::kOk;
      return out;
    }
    if (it == options.maxIterations) break;
    const auto J = solver.inputJacobian(e);
    if (!J || std::abs(J->determinant()) < 1e-12) {
      out.status = ExactInverseStatus::kSingular;
      out.error = "the equilibrium map is singular at u = " + point(u);
      return out;
    }
    const Eigen::Vector2d du = -J->inverse() * (e.Xc - Xc);
    bool accepted = false;
    double alpha = 1.0;
    for (int k = 0; k < kMaxBacktracks && !accepted; ++k, alpha *= 0.5) {
      const Eigen::Vector2d uTrial = u + alpha * du;
      Equilibrium trial = solver.solve(uTrial, e);
      if (!trial.ok()) continue;
      const double trialMiss = (trial.Xc - Xc).norm();
      if (trialMiss < (1.0 - 1e-4 * alpha) * miss || trialMiss <= options.toleranceMm) {
        u = uTrial;
        e = std::move(trial);
        miss = trialMiss;
        accepted = true;
      }
    }
    if (!accepted) {
      out.status = ExactInverseStatus::kOutOfReach;
      out.error = "Xc = " + point(Xc) + " is out of reach: the closest equilibrium found is " +
                  point(e.Xc) + " at u = " + point(u) + " (" + numberText(miss) + " mm off)";
      return out;
    }
  }
  out.status = ExactInverseStatus::kNoConvergence;
  out.error = "no convergence in " + std::to_string(options.maxIterations) +
              " Newton iterations (" + numberText(miss) + " mm off)";
  return out;
}

}  // namespace

ExactInverse exactInverse(const EquilibriumSolver& solver, const LinearMap& start,
                          const Eigen::Vector2d& Xc, const ExactInverseOptions& options) {
  ExactInverse out;
  if (!Xc.allFinite()) {
    out.error = "the target Xc = " + point(Xc) + " is not finite";
    return out;
  }
  if (!(start.k > 0.0) || !std::isfinite(start.k) || !start.B.allFinite() ||
      std::abs(start.B.determinant()) < 1e-9) {
    out.status = ExactInverseStatus::kBadStart;
    out.error = "the linear map to start from is degenerate (k = " + numberText(start.k) + ")";
    return out;
  }
  // The linear inverse can overshoot into inputs without an equilibrium; pull it towards u = 0
  // until one exists.
  Eigen::Vector2d u = start.inverse(Xc);
  Equilibrium e = solver.solve(u);
  for (int k = 0; k < kMaxStartHalvings && !e.ok(); ++k) {
    u *= 0.5;
    e = solver.solve(u);
  }
  if (!e.ok()) {
    out.status = ExactInverseStatus::kNoEquilibrium;
    out.u = u;
    out.equilibrium = e;
    out.error =
        "no equilibrium near the linear inverse u = " + point(start.inverse(Xc)) + ": " + e.reason;
    return out;
  }
  return newton(solver, std::move(u), std::move(e), Xc, options);
}

ExactInverse exactInverseFrom(const EquilibriumSolver& solver, const Equilibrium& from,
                              const Eigen::Vector2d& Xc, const ExactInverseOptions& options) {
  if (!Xc.allFinite()) {
    ExactInverse out;
    out.error = "the target Xc = " + point(Xc) + " is not finite";
    return out;
  }
  if (!from.ok()) {
    ExactInverse out;
    out.status = ExactInverseStatus::kBadStart;
    out.error = "the equilibrium to start from is not solved: " + from.reason;
    return out;
  }
  return newton(solver, from.u, from, Xc, options);
}

}  // namespace ballcloth::model
