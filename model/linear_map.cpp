#include "model/linear_map.h"

#include <ceres/iteration_callback.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <chrono>
#include <cmath>
#include <deque>
#include <numbers>
#include <vector>

#include "model/equilibrium_solver.h"
#include "model/linear_map_residual.h"

namespace ballcloth::model {
namespace {

struct GridSolution {
  std::vector<Eigen::Vector2d> u;
  std::vector<Equilibrium> eq;
  int solved = 0;
  bool cancelled = false;
  int done = 0;  // inputs tried
};

// Reports each Levenberg-Marquardt iteration and stops the solver when the caller cancels.
class ProgressIterationCallback : public ceres::IterationCallback {
 public:
  ProgressIterationCallback(const FitProgressCallback& progress, int total, bool& cancelled)
      : progress_(progress), total_(total), cancelled_(cancelled) {}

  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    if (progress_({FitStage::kFittingMap, total_, total_})) return ceres::SOLVER_CONTINUE;
    cancelled_ = true;
    return ceres::SOLVER_ABORT;
  }

 private:
  const FitProgressCallback& progress_;
  int total_;
  bool& cancelled_;
};

// Solves every grid input by continuation: breadth-first from the input nearest u = 0, each input
// warm-started from the solved neighbour that reached it (the solver falls back to a cold start by
// itself); inputs no solved neighbour reaches get a cold solve.
GridSolution solveGrid(const EquilibriumSolver& solver, const std::vector<double>& values,
                       const FitProgressCallback& progress) {
  const int n = static_cast<int>(values.size());
  GridSolution out;
  out.u.resize(static_cast<std::size_t>(n * n));
  out.eq.resize(out.u.size());
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) out.u[i * n + j] = {values[i], values[j]};
  }
  int centre = 0;
  for (int i = 1; i < n; ++i) {
    if (std::abs(values[i]) < std::abs(values[centre])) centre = i;
  }
  std::vector<char> visited(out.u.size(), 0);
  std::deque<std::pair<int, int>> queue;  // (input, the solved neighbour that reached it or -1)
  const auto enqueueNeighbours = [&](int index) {
    const int i = index / n;
    const int j = index % n;
    const int di[4] = {1, -1, 0, 0};
    const int dj[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int ii = i + di[k];
      const int jj = j + dj[k];
      if (ii < 0 || jj < 0 || ii >= n || jj >= n || visited[ii * n + jj]) continue;
      visited[ii * n + jj] = 1;
      queue.emplace_back(ii * n + jj, index);
    }
  };
  const int total = static_cast<int>(out.u.size());
  const auto solveAt = [&](int index, int from) {
    out.eq[index] =
        from < 0 ? solver.solve(out.u[index]) : solver.solve(out.u[index], out.eq[from]);
    ++out.done;
    if (progress && !progress({FitStage::kSolvingGrid, out.done, total})) out.cancelled = true;
    if (!out.eq[index].ok()) return;
    ++out.solved;
    enqueueNeighbours(index);
  };
  for (int index = centre * n + centre; index >= 0 && !out.cancelled;) {
    visited[index] = 1;
    solveAt(index, -1);
    while (!queue.empty() && !out.cancelled) {
      const auto [next, from] = queue.front();
      queue.pop_front();
      solveAt(next, from);
    }
    index = -1;
    for (std::size_t k = 0; k < visited.size() && index < 0; ++k) {
      if (!visited[k]) index = static_cast<int>(k);
    }
  }
  return out;
}

// Fits k and B to the points by Levenberg-Marquardt into fit (whose inputs, solved and timing the
// caller keeps); progress as fitLinearMap's, at the stage kFittingMap with solved = total = inputs.
void fitPoints(const std::vector<Eigen::Vector2d>& u, const std::vector<Eigen::Vector2d>& Xc,
               const FitProgressCallback& progress, LinearFit& fit) {
  const auto cancelled = [&]() {
    fit.status = FitStatus::kCancelled;
    fit.error = "cancelled after " + std::to_string(fit.inputs) + " of " +
                std::to_string(fit.inputs) + " grid inputs";
  };
  if (progress && !progress({FitStage::kFittingMap, fit.inputs, fit.inputs})) return cancelled();

  // Start Levenberg-Marquardt at the unconstrained least-squares map M = sum Xc u^T (sum u u^T)^-1,
  // split into a common column norm and the two column angles.
  Eigen::Matrix2d uu = Eigen::Matrix2d::Zero();
  Eigen::Matrix2d xu = Eigen::Matrix2d::Zero();
  for (std::size_t k = 0; k < u.size(); ++k) {
    uu += u[k] * u[k].transpose();
    xu += Xc[k] * u[k].transpose();
  }
  if (std::abs(uu.determinant()) < 1e-12 * std::max(1.0, uu.squaredNorm())) {
    fit.status = FitStatus::kTooFewSolved;
    fit.error = "only " + std::to_string(fit.solved) + " of " + std::to_string(fit.inputs) +
                " grid inputs have an equilibrium: too few to fit k and B";
    return;
  }
  const Eigen::Matrix2d M = xu * uu.inverse();
  double k = 0.5 * (M.col(0).norm() + M.col(1).norm());
  double theta1 = std::atan2(M(1, 0), M(0, 0));
  double theta2 = std::atan2(M(1, 1), M(0, 1));

  ceres::Problem problem;
  for (std::size_t i = 0; i < u.size(); ++i) {
    problem.AddResidualBlock(LinearMapResidual::Create(u[i], Xc[i]), nullptr, &k, &theta1, &theta2);
  }
  ceres::Solver::Options options;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.linear_solver_type = ceres::DENSE_QR;
  options.logging_type = ceres::SILENT;
  options.function_tolerance = 1e-14;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-12;
  options.max_num_iterations = 100;
  bool lmCancelled = false;
  ProgressIterationCallback iterationCallback(progress, fit.inputs, lmCancelled);
  if (progress) options.callbacks.push_back(&iterationCallback);
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  if (lmCancelled) return cancelled();
  if (!summary.IsSolutionUsable()) {
    fit.status = FitStatus::kSolverFailed;
    fit.error = "Levenberg-Marquardt failed: " + summary.message;
    return;
  }
  // (k, B) and (-k, -B) are the same map; report k > 0.
  if (k < 0.0) {
    k = -k;
    theta1 += std::numbers::pi;
    theta2 += std::numbers::pi;
  }
  fit.map.k = k;
  fit.map.B << std::cos(theta1), std::cos(theta2), std::sin(theta1), std::sin(theta2);
  double sumSquares = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    sumSquares += (Xc[i] - fit.map.forward(u[i])).squaredNorm();
  }
  fit.rmseMm = std::sqrt(sumSquares / static_cast<double>(u.size()));
  fit.ok = true;
  fit.status = FitStatus::kOk;
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

LinearFit fitLinearMap(const Params& p, const Grid& g, const FitProgressCallback& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  LinearFit fit;
  // Every return, failed or not, says how long it took.
  const auto done = [&]() -> const LinearFit& {
    fit.seconds = secondsSince(t0);
    return fit;
  };
  if (auto e = validate(p)) {
    fit.status = FitStatus::kInvalidParams;
    fit.error = *e;
    return done();
  }
  if (auto e = validate(g)) {
    fit.status = FitStatus::kInvalidGrid;
    fit.error = *e;
    return done();
  }
  const EquilibriumSolver solver(p);
  const GridSolution grid = solveGrid(solver, gridValues(g), progress);
  fit.inputs = static_cast<int>(grid.u.size());
  fit.solved = grid.solved;
  if (grid.cancelled) {
    fit.status = FitStatus::kCancelled;
    fit.error = "cancelled after " + std::to_string(grid.done) + " of " +
                std::to_string(fit.inputs) + " grid inputs";
    return done();
  }
  std::vector<Eigen::Vector2d> u;
  std::vector<Eigen::Vector2d> Xc;
  for (std::size_t k = 0; k < grid.u.size(); ++k) {
    if (!grid.eq[k].ok()) continue;
    u.push_back(grid.u[k]);
    Xc.push_back(grid.eq[k].Xc);
  }
  fitPoints(u, Xc, progress, fit);
  return done();
}

LinearFit fitLinearMapToPoints(const std::vector<Eigen::Vector2d>& u,
                               const std::vector<Eigen::Vector2d>& Xc, int inputs,
                               const FitProgressCallback& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  LinearFit fit;
  fit.inputs = std::max(inputs, static_cast<int>(u.size()));
  fit.solved = static_cast<int>(u.size());
  if (u.size() != Xc.size()) {
    fit.status = FitStatus::kInvalidGrid;
    fit.error = "the fit needs one contact point per input (got " + std::to_string(u.size()) +
                " inputs and " + std::to_string(Xc.size()) + " contact points)";
  } else {
    fitPoints(u, Xc, progress, fit);
  }
  fit.seconds = secondsSince(t0);
  return fit;
}

}  // namespace ballcloth::model
