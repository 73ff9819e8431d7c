#include "model/exact_input_plan.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "model/equilibrium_solver.h"
#include "model/number_text.h"

namespace ballcloth::model {
namespace {

constexpr int kMinPoints = 8;
constexpr int kMaxPoints = 65536;

std::string point(const Eigen::Vector2d& v) {
  return "(" + numberText(v.x()) + ", " + numberText(v.y()) + ") mm";
}

}  // namespace

ExactPlan planExactInput(const Orbit& orbit, const LinearMap& map, const Params& params,
                         double zLimitMm, const ExactPlanOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  ExactPlan out;
  const auto done = [&]() -> ExactPlan& {
    out.report.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  };
  const auto invalid = [&](std::string message) -> ExactPlan& {
    out.status = ExactPlanStatus::kInvalidInput;
    out.error = std::move(message);
    return done();
  };
  try {
    InputPlan linear(orbit, map, zLimitMm);  // validates orbit, map and limit
  } catch (const std::invalid_argument& e) {
    return invalid(e.what());
  }
  if (auto e = validate(params)) return invalid(*e);
  if (options.points < kMinPoints || options.points > kMaxPoints) {
    return invalid("the exact plan needs " + std::to_string(kMinPoints) + " to " +
                   std::to_string(kMaxPoints) + " points per period, got " +
                   std::to_string(options.points));
  }
  if (!(options.maxContactErrorMm > 0.0)) {
    return invalid("the interpolation tolerance must be positive, got " +
                   numberText(options.maxContactErrorMm) + " mm");
  }
  const double periodS = orbit.periodS();
  if (!std::isfinite(periodS)) {
    out.status = ExactPlanStatus::kNotPeriodic;
    out.error = "the orbit never repeats, so no period can be sampled: choose a rational ratio";
    return done();
  }

  const EquilibriumSolver solver(params);
  const int n = options.points;
  const double h = periodS / n;
  out.report.points = n;
  // Solves at t from the equilibrium `from` (if solved), falling back to the linear start.
  const auto solveAt = [&](double t, const Equilibrium* from) {
    const Eigen::Vector2d Xc = orbit.at(t);
    ExactInverse inv;
    if (from && from->ok()) inv = exactInverseFrom(solver, *from, Xc, options.inverse);
    if (!inv.ok) inv = exactInverse(solver, map, Xc, options.inverse);
    out.report.newtonIterations += inv.iterations;
    if (!inv.ok) {
      out.status = ExactPlanStatus::kInverseFailed;
      out.failedTS = t;
      out.failedXcMm = Xc;
      out.error = "no exact inverse at t = " + numberText(t) + " s, Xcr = " + point(Xc) + ": " +
                  inv.error;
      out.inverse = inv;
    }
    return inv;
  };

  std::vector<Equilibrium> nodes;
  nodes.reserve(static_cast<std::size_t>(n));
  std::vector<Eigen::Vector2d> u;
  u.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    ExactInverse inv = solveAt(i * h, nodes.empty() ? nullptr : &nodes.back());
    if (!inv.ok) return done();
    u.push_back(inv.u);
    nodes.push_back(std::move(inv.equilibrium));
  }
  auto spline = std::make_shared<const PeriodicSpline>(u, periodS);

  // Midpoints: the spline against the exact inverse, and the contact point the spline gives.
  for (int i = 0; i < n; ++i) {
    const double t = (i + 0.5) * h;
    const ExactInverse inv = solveAt(t, &nodes[static_cast<std::size_t>(i)]);
    if (!inv.ok) return done();
    const Eigen::Vector2d us = spline->at(t);
    out.report.maxInputErrorMm = std::max(out.report.maxInputErrorMm, (us - inv.u).norm());
    const Equilibrium e = solver.solve(us, inv.equilibrium);
    const double miss = e.ok() ? (e.Xc - orbit.at(t)).norm() : INFINITY;
    out.report.maxContactErrorMm = std::max(out.report.maxContactErrorMm, miss);
    // What the linear inverse would have drawn at the node (for the report only).
    const Equilibrium linear =
        solver.solve(map.inverse(orbit.at(i * h)), nodes[static_cast<std::size_t>(i)]);
    if (linear.ok()) {
      out.report.linearContactErrorMm =
          std::max(out.report.linearContactErrorMm, (linear.Xc - orbit.at(i * h)).norm());
    }
  }
  if (!(out.report.maxContactErrorMm <= options.maxContactErrorMm)) {
    out.status = ExactPlanStatus::kInterpolationOff;
    out.error = "between the " + std::to_string(n) +
                " exact points the interpolated input misses the orbit by up to " +
                numberText(out.report.maxContactErrorMm) + " mm (tolerance " +
                numberText(options.maxContactErrorMm) + " mm): use more points";
    return done();
  }
  for (int i = 0; i < 16 * n; ++i) {
    out.report.peakSpeedMmPerS = std::max(
        out.report.peakSpeedMmPerS, spline->derivativeAt(periodS * i / (16 * n)).cwiseAbs().maxCoeff());
  }
  out.plan = InputPlan::interpolating(orbit, map, std::move(spline), zLimitMm);
  out.ok = true;
  out.status = ExactPlanStatus::kOk;
  return done();
}

}  // namespace ballcloth::model
