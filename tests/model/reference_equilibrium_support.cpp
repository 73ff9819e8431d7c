#include "reference_equilibrium_support.h"

#include <ceres/autodiff_cost_function.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace ballcloth::model::testing {
namespace {

constexpr double kS3 = 1.7320508075688772;

// The bench triangle written out again here (not taken from model/equilibrium.cpp).
Eigen::Vector3d anchor(const Params& p, const Eigen::Vector2d& u, int i) {
  const double z[3] = {u[0], u[1], p.z3};
  const double x[3] = {-p.a / 2, p.a / 2, 0.0};
  const double y[3] = {-kS3 * p.a / 6, -kS3 * p.a / 6, kS3 * p.a / 3};
  return {x[i], y[i], z[i]};
}

Eigen::Vector2d vertex(const Params& p, int i) {
  const double x[3] = {-p.A / 2, p.A / 2, 0.0};
  const double y[3] = {-kS3 * p.A / 6, -kS3 * p.A / 6, kS3 * p.A / 3};
  return {x[i], y[i]};
}

// G_{i+3} and G_{i+6} of strand i for unknowns xG and gamma_i, with l_i known.
struct StrandShapeResidual {
  Eigen::Vector3d x;
  double l;
  double R;

  template <typename T>
  bool operator()(const T* xG, const T* gamma, T* r) const {
    using std::cos;
    using std::sin;
    using std::sqrt;
    const T dx = T(x.x()) - xG[0];
    const T dy = T(x.y()) - xG[1];
    const T h = sqrt(dx * dx + dy * dy);
    const T straight = T(l) - T(R) * gamma[0];
    r[0] = straight * cos(gamma[0]) + T(R) * sin(gamma[0]) - h;
    r[1] = straight * sin(gamma[0]) - T(R) * cos(gamma[0]) - (T(x.z()) - xG[2]);
    return true;
  }
};

}  // namespace

ReferenceShape referenceShape(const Params& p, const Eigen::Vector2d& u, const Eigen::Vector2d& Xc,
                              const Eigen::Vector3d& xGStart, const Eigen::Vector3d& gammaStart) {
  ReferenceShape out;
  double xG[3] = {xGStart.x(), xGStart.y(), xGStart.z()};
  double gamma[3] = {gammaStart.x(), gammaStart.y(), gammaStart.z()};
  ceres::Problem problem;
  std::array<StrandShapeResidual, 3> strands;
  for (int i = 0; i < 3; ++i) {
    strands[i] = {anchor(p, u, i), (vertex(p, i) - Xc).norm(), p.R};
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<StrandShapeResidual, 2, 3, 1>(
                                 new StrandShapeResidual(strands[i])),
                             nullptr, xG, &gamma[i]);
    problem.SetParameterLowerBound(&gamma[i], 0, 0.0);
    problem.SetParameterUpperBound(&gamma[i], 0, std::numbers::pi);
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.logging_type = ceres::SILENT;
  options.function_tolerance = 1e-20;
  options.gradient_tolerance = 1e-20;
  options.parameter_tolerance = 1e-16;
  options.max_num_iterations = 200;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  out.xG = {xG[0], xG[1], xG[2]};
  out.gamma = {gamma[0], gamma[1], gamma[2]};
  for (int i = 0; i < 3; ++i) {
    double r[2];
    strands[i](xG, &gamma[i], r);
    out.maxResidualMm = std::max({out.maxResidualMm, std::abs(r[0]), std::abs(r[1])});
  }
  // The printed equations also admit strands whose arc is longer than the cloth (l_i - R gamma_i <
  // 0, a straight part of negative length); those are not a cloth.
  bool straightPartsExist = true;
  for (int i = 0; i < 3; ++i) straightPartsExist &= strands[i].l - p.R * gamma[i] >= 0.0;
  out.ok = summary.IsSolutionUsable() && out.maxResidualMm < 1e-9 && straightPartsExist;
  return out;
}

ReferenceMinimum referenceMinimum(const Params& p, const Eigen::Vector2d& u,
                                  const Eigen::Vector2d& XcStart, double simplexMm,
                                  const std::optional<Eigen::Vector3d>& xGStart) {
  ReferenceMinimum out;
  // Straight strands from a point below the centroid: l^2 = rho^2 + depth^2.
  const double rho = p.a / kS3;
  const double reach = p.A / kS3;
  const double depth = std::sqrt(reach * reach - rho * rho);
  Eigen::Vector3d xGGuess(0, 0, (u[0] + u[1] + p.z3) / 3 - depth + p.R);
  Eigen::Vector3d gammaGuess = Eigen::Vector3d::Constant(std::atan2(depth, rho));
  if (xGStart) xGGuess = *xGStart;
  ReferenceShape last;
  const auto zG = [&](const Eigen::Vector2d& Xc) -> double {
    ++out.evaluations;
    ReferenceShape s = referenceShape(p, u, Xc, xGGuess, gammaGuess);
    if (!s.ok) return INFINITY;
    xGGuess = s.xG;
    gammaGuess = s.gamma;
    return s.xG.z();
  };
  std::array<Eigen::Vector2d, 3> v = {XcStart, XcStart + Eigen::Vector2d(simplexMm, 0),
                                      XcStart + Eigen::Vector2d(0, simplexMm)};
  std::array<double, 3> f = {zG(v[0]), zG(v[1]), zG(v[2])};
  for (int it = 0; it < 4000; ++it) {
    std::array<int, 3> order = {0, 1, 2};
    std::sort(order.begin(), order.end(), [&](int a, int b) { return f[a] < f[b]; });
    const int best = order[0];
    const int mid = order[1];
    const int worst = order[2];
    if ((v[worst] - v[best]).norm() < 1e-8 && (v[mid] - v[best]).norm() < 1e-8) break;
    const Eigen::Vector2d centre = 0.5 * (v[best] + v[mid]);
    const Eigen::Vector2d reflected = centre + (centre - v[worst]);
    const double fr = zG(reflected);
    if (fr < f[best]) {
      const Eigen::Vector2d expanded = centre + 2.0 * (centre - v[worst]);
      const double fe = zG(expanded);
      if (fe < fr) {
        v[worst] = expanded;
        f[worst] = fe;
      } else {
        v[worst] = reflected;
        f[worst] = fr;
      }
    } else if (fr < f[mid]) {
      v[worst] = reflected;
      f[worst] = fr;
    } else {
      const Eigen::Vector2d contracted = centre + 0.5 * (v[worst] - centre);
      const double fc = zG(contracted);
      if (fc < f[worst]) {
        v[worst] = contracted;
        f[worst] = fc;
      } else {
        for (int k : {mid, worst}) {
          v[k] = v[best] + 0.5 * (v[k] - v[best]);
          f[k] = zG(v[k]);
        }
      }
    }
  }
  const int best = static_cast<int>(std::min_element(f.begin(), f.end()) - f.begin());
  out.Xc = v[best];
  out.shape = referenceShape(p, u, out.Xc, xGGuess, gammaGuess);
  out.ok = out.shape.ok && std::isfinite(f[best]);
  return out;
}

}  // namespace ballcloth::model::testing
