#include "model/equilibrium_solver.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "model/cloth_constraints.h"
#include "model/reduced_equilibrium.h"

namespace ballcloth::model {
namespace {

constexpr int kMaxIterations = 60;
constexpr int kMaxBacktracks = 24;
constexpr double kStepToleranceMm = 1e-9;
// Newton steps are capped so that a poor start does not throw the contact off the cloth.
constexpr double kMaxStepMm = 10.0;
constexpr double kNegativeCurvatureStepMm = 1.0;
constexpr double kMaxResidualMm = 1e-9;
// Armijo slack: at convergence zG differs by rounding only (~1e-14 of ~100 mm).
constexpr double kArmijo = 1e-4;
constexpr double kRoundingSlackMm = 1e-12;
// The manifold Hessian is positive definite when its small eigenvalue exceeds this share of its
// large one (a relative test: the Hessian is in 1/mm and scales with the geometry).
constexpr double kMinCurvatureRatio = 1e-9;
// Continuation in u gives up when its step falls below this share of the whole path.
constexpr double kMinContinuationStep = 1.0 / 1024.0;
constexpr int kMaxContinuationSteps = 64;

struct Descent {
  bool converged = false;
  ReducedState state;
  int iterations = 0;
  NoEquilibriumReason why;
};

NoEquilibriumReason because(NoEquilibriumCode code) {
  NoEquilibriumReason r;
  r.code = code;
  return r;
}

// The Newton step -H^-1 g with H's eigenvalues made positive (so it always descends), capped.
Eigen::Vector2d newtonStep(const ReducedState& s) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(s.H);
  const Eigen::Vector2d ev = eig.eigenvalues();
  const double floor = std::max(1e-6 * ev.cwiseAbs().maxCoeff(), 1e-12);
  const Eigen::Vector2d inv(1.0 / std::max(std::abs(ev[0]), floor),
                            1.0 / std::max(std::abs(ev[1]), floor));
  Eigen::Vector2d p =
      -(eig.eigenvectors() * inv.asDiagonal() * eig.eigenvectors().transpose()) * s.g;
  // Where zG curves down (a saddle or a maximum along the manifold) the gradient alone can lead
  // onto the stationary point; stepping along the downward curvature leaves it.
  if (ev[0] < 0.0) {
    Eigen::Vector2d v = eig.eigenvectors().col(0);
    if (v.dot(s.g) > 0.0) v = -v;
    p += kNegativeCurvatureStepMm * v;
  }
  const double n = p.norm();
  if (n > kMaxStepMm) p *= kMaxStepMm / n;
  return p;
}

Descent descend(const StrandGeometry& geo, const Eigen::Vector2d& Xc, const Eigen::Vector3d& xG) {
  Descent out;
  if (auto f = evaluateReduced(geo, Xc, xG, out.state); f != ReducedFailure::kNone) {
    out.why = because(NoEquilibriumCode::kInfeasibleStart);
    out.why.geometry = f;
    out.why.XcMm = Xc;
    return out;
  }
  ReducedState trial;
  for (int it = 1; it <= kMaxIterations; ++it) {
    out.iterations = it;
    ReducedState& s = out.state;
    const Eigen::Vector2d p = newtonStep(s);
    const double slope = s.g.dot(p);
    double alpha = 1.0;
    bool accepted = false;
    ReducedFailure lastFailure = ReducedFailure::kNone;
    for (int k = 0; k < kMaxBacktracks; ++k, alpha *= 0.5) {
      // Only feasibility and zG are needed to judge a trial point; derivatives follow acceptance.
      lastFailure = restoreBallCentre(geo, s.Xc + alpha * p, s.xG + alpha * (s.S * p), trial);
      if (lastFailure != ReducedFailure::kNone) continue;
      const double slack = kRoundingSlackMm * (1.0 + std::abs(s.xG.z()));
      if (trial.xG.z() <= s.xG.z() + kArmijo * alpha * slope + slack) {
        accepted = true;
        break;
      }
    }
    if (accepted) lastFailure = computeDerivatives(geo, trial);
    if (!accepted || lastFailure != ReducedFailure::kNone) {
      out.why = because(NoEquilibriumCode::kNoLowerPoint);
      out.why.XcMm = s.Xc;
      out.why.geometry = lastFailure;
      return out;
    }
    const double stepMm = alpha * p.norm();
    std::swap(s, trial);
    if (alpha == 1.0 && stepMm <= kStepToleranceMm) {
      out.converged = true;
      return out;
    }
  }
  out.why = because(NoEquilibriumCode::kNoConvergence);
  out.why.count = kMaxIterations;
  out.why.value = out.state.g.norm();
  return out;
}

// Follows the equilibrium from state `from` at input uFrom to u (continuation in u): each step
// starts at the first-order prediction and halves on failure, doubles on success.
Descent continueTo(const Params& p, const Descent& from, const Eigen::Vector2d& uFrom,
                   const Eigen::Vector2d& u) {
  Descent current = from;
  Eigen::Vector2d uCurrent = uFrom;
  int iterations = from.iterations;
  NoEquilibriumReason lastWhy;
  double t = 0.0;
  double dt = 1.0;
  for (int attempt = 0; t < 1.0; ++attempt) {
    if (dt < kMinContinuationStep || attempt == kMaxContinuationSteps) {
      current.converged = false;
      current.why = lastWhy;
      current.why.context = NoEquilibriumContext::kContinuation;
      current.why.uFromMm = uFrom;
      current.why.uEndMm = uCurrent;
      current.iterations = iterations;
      return current;
    }
    const double tNext = std::min(1.0, t + dt);
    const Eigen::Vector2d uNext = uFrom + tNext * (u - uFrom);
    Eigen::Matrix2d dXcdu = inputSensitivity(current.state);
    if (!dXcdu.allFinite()) dXcdu.setZero();
    Eigen::Vector2d Xc;
    Eigen::Vector3d xG;
    predictAlongInput(current.state, dXcdu, uNext - uCurrent, Xc, xG);
    // Near a fold the sensitivity blows up; a prediction far off the last point is worthless.
    if ((Xc - current.state.Xc).norm() > kMaxStepMm) {
      Xc = current.state.Xc;
      xG = current.state.xG;
    }
    Descent next = descend(StrandGeometry::make(p, uNext), Xc, xG);
    iterations += next.iterations;
    if (next.converged) {
      current = std::move(next);
      uCurrent = uNext;
      t = tNext;
      dt *= 2.0;
    } else {
      lastWhy = next.why;
      dt *= 0.5;
    }
  }
  current.iterations = iterations;
  return current;
}

// The only proven obstruction that is cheap to test: the cloth between anchors i and j runs through
// the contact point, so |x_i - x_j| <= l_i + l_j, and l_i + l_j <= 2 A over the whole cloth.
std::optional<NoEquilibriumReason> anchorsOutOfReach(const Params& p, const StrandGeometry& geo) {
  for (int i = 0; i < 3; ++i) {
    for (int j = i + 1; j < 3; ++j) {
      const double gap = (geo.x[i] - geo.x[j]).norm();
      if (gap >= 2.0 * p.A) {
        NoEquilibriumReason r = because(NoEquilibriumCode::kAnchorsOutOfReach);
        r.anchor = i + 1;
        r.otherAnchor = j + 1;
        r.valueMm = gap;
        r.limitMm = 2.0 * p.A;
        return r;
      }
    }
  }
  return std::nullopt;
}

Equilibrium failure(const Eigen::Vector2d& u, EquilibriumStatus status, NoEquilibriumReason why,
                    int iterations) {
  Equilibrium e;
  e.status = status;
  e.reason = describe(why);
  e.why = std::move(why);
  e.u = u;
  e.iterations = iterations;
  return e;
}

// Checks that a converged descent is a taut, strict minimum and fills the result.
Equilibrium finish(const Params& p, const Eigen::Vector2d& u, const StrandGeometry& geo,
                   const Descent& d) {
  const ReducedState& s = d.state;
  auto fail = [&](NoEquilibriumCode code, int anchor, double value, double value2 = 0.0) {
    NoEquilibriumReason why = because(code);
    why.anchor = anchor;
    why.value = value;
    why.value2 = value2;
    why.valueMm = value;
    why.XcMm = s.Xc;
    return failure(u, EquilibriumStatus::kNoEquilibrium, std::move(why), d.iterations);
  };
  Equilibrium e;
  e.u = u;
  e.Xc = s.Xc;
  e.xG = s.xG;
  e.l = s.l;
  e.iterations = d.iterations;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d r = geo.x[i] - s.xG;
    e.gamma[i] = strandGamma(r.data(), p.R);
    if (!(s.lambda[i] > 0.0)) {
      return fail(NoEquilibriumCode::kSlackStrand, i + 1, s.lambda[i] * p.massKg * p.gMPerS2);
    }
    if (e.gamma[i] < 0.0) return fail(NoEquilibriumCode::kStrandLeavesBall, i + 1, e.gamma[i]);
  }
  const Eigen::Vector2d curvature =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(s.H, Eigen::EigenvaluesOnly).eigenvalues();
  if (!(curvature[0] > kMinCurvatureRatio * std::abs(curvature[1]))) {
    return fail(NoEquilibriumCode::kNotStrictMinimum, 0, curvature[0], curvature[1]);
  }
  e.tensionN = s.lambda * (p.massKg * p.gMPerS2);
  e.maxResidualMm = constraintResiduals(p, e).lpNorm<Eigen::Infinity>();
  if (!(e.maxResidualMm < kMaxResidualMm)) {
    return fail(NoEquilibriumCode::kConstraintsUnmet, 0, e.maxResidualMm);
  }
  e.status = EquilibriumStatus::kOk;
  for (int i = 0; i < 3; ++i) e.curves[i] = strandCurve(p, e, i);
  return e;
}

}  // namespace

EquilibriumSolver::EquilibriumSolver(const Params& p) : params_(p) {}

Equilibrium EquilibriumSolver::solve(const Eigen::Vector2d& u) const {
  if (auto e = validate(params_)) {
    NoEquilibriumReason why = because(NoEquilibriumCode::kInvalidParams);
    why.paramsError = *e;
    return failure(u, EquilibriumStatus::kInvalidParams, std::move(why), 0);
  }
  if (!u.allFinite()) {
    NoEquilibriumReason why = because(NoEquilibriumCode::kInputNotFinite);
    why.uMm = u;
    return failure(u, EquilibriumStatus::kInvalidInput, std::move(why), 0);
  }
  const StrandGeometry geo = StrandGeometry::make(params_, u);
  if (auto e = anchorsOutOfReach(params_, geo)) {
    return failure(u, EquilibriumStatus::kNoEquilibrium, *e, 0);
  }
  // The cold start is the symmetric input (z3, z3), whose equilibrium has Xc = 0 and xG below the
  // centroid; from there the equilibrium is followed to u, since far from it Xc = 0 may admit no
  // ball position at all.
  const Eigen::Vector2d uSymmetric(params_.z3, params_.z3);
  const StrandGeometry geoSymmetric = StrandGeometry::make(params_, uSymmetric);
  Eigen::Vector3d l;
  for (int i = 0; i < 3; ++i) l[i] = geoSymmetric.X[i].norm();
  Descent d = descend(geoSymmetric, Eigen::Vector2d::Zero(), symmetricBallCentre(geoSymmetric, l));
  if (!d.converged) {
    NoEquilibriumReason why = d.why;
    why.context = NoEquilibriumContext::kLevelAnchors;
    return failure(u, EquilibriumStatus::kNoEquilibrium, std::move(why), d.iterations);
  }
  if (u != uSymmetric) d = continueTo(params_, d, uSymmetric, u);
  if (!d.converged) return failure(u, EquilibriumStatus::kNoEquilibrium, d.why, d.iterations);
  return finish(params_, u, geo, d);
}

Equilibrium EquilibriumSolver::solve(const Eigen::Vector2d& u, const Equilibrium& warm) const {
  if (!warm.ok() || !warm.u.allFinite() || !u.allFinite() || validate(params_)) return solve(u);
  Descent from;
  if (evaluateReduced(StrandGeometry::make(params_, warm.u), warm.Xc, warm.xG, from.state) ==
      ReducedFailure::kNone) {
    from.converged = true;
    const Descent d = continueTo(params_, from, warm.u, u);
    if (d.converged) {
      Equilibrium e = finish(params_, u, StrandGeometry::make(params_, u), d);
      if (e.ok()) return e;
    }
  }
  return solve(u);
}

std::optional<Eigen::Matrix2d> EquilibriumSolver::inputJacobian(const Equilibrium& eq) const {
  if (!eq.ok()) return std::nullopt;
  const StrandGeometry geo = StrandGeometry::make(params_, eq.u);
  ReducedState s;
  if (evaluateReduced(geo, eq.Xc, eq.xG, s) != ReducedFailure::kNone) return std::nullopt;
  const Eigen::Matrix2d J = inputSensitivity(s);
  if (!J.allFinite()) return std::nullopt;
  return J;
}

}  // namespace ballcloth::model
