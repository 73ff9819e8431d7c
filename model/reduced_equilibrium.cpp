#include "model/reduced_equilibrium.h"

#include <ceres/jet.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "model/cloth_constraints.h"
#include "model/equilibrium.h"

namespace ballcloth::model {
namespace {

// The inner solve stops at this max |L_i - l_i|; lengths are ~100 mm, so this is ~50 ulp.
constexpr double kInnerToleranceMm = 1e-12;
// Where backtracking stalls at rounding level the point is still feasible to well below the 1e-9 mm
// the solver promises.
constexpr double kInnerStallToleranceMm = 1e-11;
constexpr int kMaxInnerIterations = 40;
constexpr int kMaxBacktracks = 24;
// |det T| of three unit tangents below this is numerically coplanar.
constexpr double kMinTangentDeterminant = 1e-10;

using Jet3 = ceres::Jet<double, 3>;

// c_i = L_i(x_i - xG) - l_i and, when wanted, the tangents t_i as rows of T.
ReducedFailure strandResiduals(const StrandGeometry& geo, const Eigen::Vector3d& l,
                               const Eigen::Vector3d& xG, Eigen::Vector3d& c, Eigen::Matrix3d* T) {
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d r = geo.x[i] - xG;
    const double h2 = r.x() * r.x() + r.y() * r.y();
    if (!std::isfinite(h2) || !std::isfinite(r.z())) return ReducedFailure::kNonFinite;
    if (!(h2 > 1e-24 * geo.R * geo.R)) return ReducedFailure::kAnchorAboveCentre;
    if (!(h2 + r.z() * r.z() > geo.R * geo.R * (1.0 + 1e-12))) {
      return ReducedFailure::kAnchorInsideBall;
    }
    c[i] = strandLength(r.data(), geo.R) - l[i];
    if (T != nullptr) {
      double t[3];
      strandTangent(r.data(), geo.R, t);
      T->row(i) << t[0], t[1], t[2];
    }
  }
  return c.allFinite() ? ReducedFailure::kNone : ReducedFailure::kNonFinite;
}

double sumOfLengths(const StrandGeometry& geo, const Eigen::Vector3d& xG) {
  double sum = 0.0;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d r = geo.x[i] - xG;
    sum += strandLength(r.data(), geo.R);
  }
  return sum;
}

}  // namespace

StrandGeometry StrandGeometry::make(const Params& p, const Eigen::Vector2d& u) {
  StrandGeometry geo;
  for (int i = 0; i < 3; ++i) {
    geo.x[i] = anchorBase(p, i, u);
    geo.X[i] = anchorCloth(p, i);
  }
  geo.R = p.R;
  return geo;
}

ReducedFailure solveBallCentre(const StrandGeometry& geo, const Eigen::Vector3d& l,
                               Eigen::Vector3d& xG, double* residualMm, int* iterations) {
  Eigen::Vector3d c;
  Eigen::Matrix3d T;
  if (auto f = strandResiduals(geo, l, xG, c, &T); f != ReducedFailure::kNone) return f;
  double norm = c.norm();
  for (int it = 0; it <= kMaxInnerIterations; ++it) {
    if (iterations != nullptr) *iterations = it;
    if (residualMm != nullptr) *residualMm = c.lpNorm<Eigen::Infinity>();
    if (c.lpNorm<Eigen::Infinity>() <= kInnerToleranceMm) return ReducedFailure::kNone;
    if (!(std::abs(T.determinant()) > kMinTangentDeterminant)) return ReducedFailure::kSingular;
    // dc/dxG = -T, so the Newton step is T^-1 c.
    const Eigen::Vector3d delta = T.inverse() * c;
    double alpha = 1.0;
    bool accepted = false;
    for (int k = 0; k < kMaxBacktracks && !accepted; ++k, alpha *= 0.5) {
      const Eigen::Vector3d trial = xG + alpha * delta;
      Eigen::Vector3d cTrial;
      Eigen::Matrix3d TTrial;
      if (strandResiduals(geo, l, trial, cTrial, &TTrial) != ReducedFailure::kNone) continue;
      const double trialNorm = cTrial.norm();
      if (trialNorm < (1.0 - 1e-4 * alpha) * norm) {
        xG = trial;
        c = cTrial;
        T = TTrial;
        norm = trialNorm;
        accepted = true;
      }
    }
    if (!accepted) {
      return c.lpNorm<Eigen::Infinity>() <= kInnerStallToleranceMm ? ReducedFailure::kNone
                                                                   : ReducedFailure::kLengthsUnmet;
    }
  }
  return ReducedFailure::kLengthsUnmet;
}

ReducedFailure restoreBallCentre(const StrandGeometry& geo, const Eigen::Vector2d& Xc,
                                 const Eigen::Vector3d& xGGuess, ReducedState& s) {
  s.Xc = Xc;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d toVertex = geo.X[i] - Xc;
    s.l[i] = toVertex.norm();
    if (!std::isfinite(s.l[i])) return ReducedFailure::kNonFinite;
    // A contact at a cloth vertex leaves that strand without length.
    if (!(s.l[i] > 1e-9)) return ReducedFailure::kLengthsUnmet;
    s.N.row(i) = toVertex.transpose() / s.l[i];
  }
  s.xG = xGGuess;
  if (auto f = solveBallCentre(geo, s.l, s.xG, &s.innerResidualMm, &s.innerIterations);
      f != ReducedFailure::kNone) {
    return f;
  }
  return ReducedFailure::kNone;
}

ReducedFailure computeDerivatives(const StrandGeometry& geo, ReducedState& s) {
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d r = geo.x[i] - s.xG;
    const Jet3 rj[3] = {Jet3(r.x(), 0), Jet3(r.y(), 1), Jet3(r.z(), 2)};
    Jet3 t[3];
    strandTangent(rj, geo.R, t);
    for (int a = 0; a < 3; ++a) {
      s.T(i, a) = t[a].a;
      s.strandHessian[i].row(a) = t[a].v.transpose();
    }
  }
  if (!(std::abs(s.T.determinant()) > kMinTangentDeterminant)) return ReducedFailure::kSingular;
  s.Tinv = s.T.inverse();
  s.lambda = s.Tinv.transpose() * Eigen::Vector3d::UnitZ();
  s.S = s.Tinv * s.N;
  s.g = s.N.transpose() * s.lambda;
  Eigen::Matrix3d ballHessian = Eigen::Matrix3d::Zero();
  Eigen::Matrix2d clothHessian = Eigen::Matrix2d::Zero();
  for (int i = 0; i < 3; ++i) {
    ballHessian += s.lambda[i] * s.strandHessian[i];
    const Eigen::Vector2d n = s.N.row(i).transpose();
    clothHessian -= s.lambda[i] * (Eigen::Matrix2d::Identity() - n * n.transpose()) / s.l[i];
  }
  const Eigen::Matrix2d H = clothHessian + s.S.transpose() * ballHessian * s.S;
  s.H = 0.5 * (H + H.transpose());
  const bool finite = s.xG.allFinite() && s.g.allFinite() && s.H.allFinite();
  return finite ? ReducedFailure::kNone : ReducedFailure::kNonFinite;
}

ReducedFailure evaluateReduced(const StrandGeometry& geo, const Eigen::Vector2d& Xc,
                               const Eigen::Vector3d& xGGuess, ReducedState& s) {
  if (auto f = restoreBallCentre(geo, Xc, xGGuess, s); f != ReducedFailure::kNone) return f;
  return computeDerivatives(geo, s);
}

Eigen::Vector3d symmetricBallCentre(const StrandGeometry& geo, const Eigen::Vector3d& l) {
  const Eigen::Vector2d centroid = (geo.x[0] + geo.x[1] + geo.x[2]).head<2>() / 3.0;
  // Highest centre on the hanging branch: each strand keeps gamma >= 0 and d >= R.
  double zHigh = INFINITY;
  for (int i = 0; i < 3; ++i) {
    const double rho = (geo.x[i].head<2>() - centroid).norm();
    const double zMax =
        rho >= geo.R ? geo.x[i].z() + geo.R : geo.x[i].z() - std::sqrt(geo.R * geo.R - rho * rho);
    zHigh = std::min(zHigh, zMax);
  }
  const double target = l.sum();
  auto excess = [&](double zG) {
    return sumOfLengths(geo, Eigen::Vector3d(centroid.x(), centroid.y(), zG)) - target;
  };
  // The total length falls as the ball rises (dL_i/dzG = -sin gamma_i < 0), so bracket and bisect.
  if (!(excess(zHigh) < 0.0)) return {centroid.x(), centroid.y(), zHigh - 1e-3 * geo.R};
  double zLow = zHigh - geo.R;
  for (int k = 0; k < 60 && excess(zLow) < 0.0; ++k) zLow -= 2.0 * (zHigh - zLow);
  for (int k = 0; k < 60 && zHigh - zLow > 1e-6; ++k) {
    const double mid = 0.5 * (zLow + zHigh);
    (excess(mid) < 0.0 ? zHigh : zLow) = mid;
  }
  return {centroid.x(), centroid.y(), 0.5 * (zLow + zHigh)};
}

namespace {

// dxG/du at fixed Xc: t_i . (dx_i - dxG) = 0 with dx_j/du_j = e_z, so T dxG = t_jz e_j.
Eigen::Vector3d ballCentreShiftAtFixedContact(const ReducedState& s, int j) {
  return s.Tinv.col(j) * s.T(j, 2);
}

}  // namespace

Eigen::Matrix2d inputSensitivity(const ReducedState& s) {
  Eigen::Matrix2d dgdu;
  for (int j = 0; j < 2; ++j) {
    const Eigen::Vector3d dxG = ballCentreShiftAtFixedContact(s, j);
    // sum_i lambda_i t_i = e_z stays true: T^T dlambda = -sum_i lambda_i H_i dr_i.
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (int i = 0; i < 3; ++i) {
      Eigen::Vector3d dr = -dxG;
      if (i == j) dr.z() += 1.0;
      rhs -= s.lambda[i] * (s.strandHessian[i] * dr);
    }
    const Eigen::Vector3d dlambda = s.Tinv.transpose() * rhs;
    dgdu.col(j) = s.N.transpose() * dlambda;
  }
  return -s.H.inverse() * dgdu;
}

void predictAlongInput(const ReducedState& s, const Eigen::Matrix2d& dXcdu,
                       const Eigen::Vector2d& du, Eigen::Vector2d& Xc, Eigen::Vector3d& xG) {
  const Eigen::Vector2d dXc = dXcdu * du;
  Xc = s.Xc + dXc;
  xG = s.xG + s.S * dXc + ballCentreShiftAtFixedContact(s, 0) * du[0] +
       ballCentreShiftAtFixedContact(s, 1) * du[1];
}

const char* describe(ReducedFailure f) {
  switch (f) {
    case ReducedFailure::kNone:
      return "no failure";
    case ReducedFailure::kAnchorInsideBall:
      return "an anchor would lie inside the ball (d_i <= R)";
    case ReducedFailure::kAnchorAboveCentre:
      return "an anchor lies straight above the ball's centre (h_i = 0), where the strand's plane "
             "is undefined";
    case ReducedFailure::kLengthsUnmet:
      return "the cloth lengths cannot be met: no ball position makes all three strands as long "
             "as the cloth from the contact point to its corners";
    case ReducedFailure::kSingular:
      return "the three strand tangents are coplanar, so the cloth cannot carry the ball's weight";
    case ReducedFailure::kNonFinite:
      return "a non-finite value appeared in the solve";
  }
  return "unknown failure";
}

}  // namespace ballcloth::model
