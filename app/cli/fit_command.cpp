// ballcloth-cli fit: the linear map Xc0 = k B u fitted over the input grid (docs/model.md section
// 4); with --physics, fitted to the points where the physics bench's ball comes to rest
// (physics_statics.h), beside the model's fit and with how far the two statics lie apart.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "app/cli/command.h"
#include "app/cli/json_output.h"
#include "app/cli/physics_options.h"
#include "device/simulation/physics_statics.h"
#include "model/equilibrium_solver.h"
#include "model/linear_map.h"

namespace ballcloth::cli {
namespace {

constexpr const char* kName = "fit";

struct FitOptions {
  model::Params params;
  model::Grid grid;
  bool json = false;
  PhysicsCommandOptions physics;
  bool progress = false;  // --progress; also on when stderr is a terminal
};

void printFit(std::ostream& out, const FitOptions& o, const model::LinearFit& f) {
  const Eigen::Matrix2d& B = f.map.B;
  out << std::fixed << std::setprecision(4) << "Linear map Xc0 = k B u (a = " << o.params.a
      << " mm, A = " << o.params.A << " mm, R = " << o.params.R << " mm)\n"
      << "  grid z1, z2 in [-" << o.grid.range << ", " << o.grid.range << "] mm, step "
      << o.grid.step << " mm: " << f.solved << " of " << f.inputs << " inputs solved\n"
      << "  k = " << f.map.k << "\n"
      << "  B = [[" << B(0, 0) << ", " << B(0, 1) << "],\n"
      << "       [" << B(1, 0) << ", " << B(1, 1) << "]]  (unit-norm columns)\n"
      << "  RMSE " << f.rmseMm << " mm, " << std::setprecision(2) << f.seconds * 1e3 << " ms\n";
}

nlohmann::json fitJson(const model::LinearFit& f) {
  return {{"k", f.map.k}, {"B", toJson(f.map.B)}, {"rmse_mm", f.rmseMm}};
}

// The physics' settled points against the model's equilibria at the same inputs.
struct StaticsDifference {
  int n = 0;
  double meanXcMm = 0.0;
  double maxXcMm = 0.0;
  double meanZgMm = 0.0;
  double maxZgMm = 0.0;
};

StaticsDifference difference(const model::Params& p, const device::PhysicsFit& fit) {
  StaticsDifference d;
  const model::EquilibriumSolver solver(p);
  for (const device::PhysicsStatics& point : fit.points) {
    if (!point.ok) continue;
    const model::Equilibrium eq = solver.solve(point.u);
    if (!eq.ok()) continue;
    const double dXc = (point.Xc - eq.Xc).norm();
    const double dZg = std::abs(point.xG.z() - eq.xG.z());
    d.meanXcMm += dXc;
    d.meanZgMm += dZg;
    d.maxXcMm = std::max(d.maxXcMm, dXc);
    d.maxZgMm = std::max(d.maxZgMm, dZg);
    ++d.n;
  }
  if (d.n > 0) {
    d.meanXcMm /= d.n;
    d.meanZgMm /= d.n;
  }
  return d;
}

int runPhysicsFit(const FitOptions& o, const device::PhysicsSettings& settings, Io& io) {
  const bool showProgress = o.progress || (&io.err == &std::cerr && isatty(STDERR_FILENO) == 1);
  model::FitProgressCallback progress;
  if (showProgress) {
    progress = [&io](const model::FitProgress& p) {
      if (p.stage == model::FitStage::kSolvingGrid) {
        io.err << "\rballcloth-cli fit: settling the physics bench, input " << p.solved << " of "
               << p.total << std::flush;
        if (p.solved == p.total) io.err << "\n";
      }
      return true;
    };
  }
  device::PhysicsFitOptions options;
  options.grid = o.grid;
  const device::PhysicsFit physics =
      device::fitPhysicsLinearMap(o.params, settings, options, progress);
  if (!physics.fit.ok) {
    const bool usage = physics.fit.status == model::FitStatus::kInvalidParams ||
                       physics.fit.status == model::FitStatus::kInvalidGrid;
    return reportFailure(io, kName, "physics: " + physics.fit.error,
                         usage ? kExitUsage : kExitFailure, o.json);
  }
  const model::LinearFit model = model::fitLinearMap(o.params, o.grid);
  const StaticsDifference d = difference(o.params, physics);
  const model::LinearFit& f = physics.fit;
  if (o.json) {
    nlohmann::json j = fitJson(f);
    j["plant"] = "physics";
    j["inputs"] = f.inputs;
    j["solved"] = f.solved;
    j["seconds"] = f.seconds;
    j["cpu_s"] = physics.cpuS;
    j["settings"] = device::toJson(settings);
    if (model.ok) j["model"] = fitJson(model);
    j["statics_vs_model"] = {{"inputs", d.n},
                             {"dXc_mean_mm", d.meanXcMm},
                             {"dXc_max_mm", d.maxXcMm},
                             {"dzG_mean_mm", d.meanZgMm},
                             {"dzG_max_mm", d.maxZgMm}};
    j["note"] = kPhysicsNote;
    printJson(io.out, j);
  } else {
    printFit(io.out, o, f);
    io.out << std::fixed << std::setprecision(4)
           << "  fitted to the physics bench's resting points (" << physics.cpuS
           << " s CPU); the quasi-static model's fit: k = " << model.map.k << ", RMSE "
           << model.rmseMm << " mm\n"
           << "  physics against the model over " << d.n << " inputs: |dXc| mean " << d.meanXcMm
           << ", max " << d.maxXcMm << " mm; |dzG| mean " << d.meanZgMm << ", max " << d.maxZgMm
           << " mm\n"
           << "  (" << kPhysicsNote << ")\n";
  }
  if (f.solved < f.inputs) {
    io.err << "ballcloth-cli fit: warning: " << f.inputs - f.solved
           << " grid inputs did not come to rest on the physics bench and were left out of the "
              "fit\n";
  }
  return kExitOk;
}

int runFit(const FitOptions& o, Io& io) {
  if (auto error = model::validate(o.params)) {
    return reportFailure(io, kName, *error, kExitUsage, o.json);
  }
  if (auto error = model::validate(o.grid)) {
    return reportFailure(io, kName, *error, kExitUsage, o.json);
  }
  device::PhysicsSettings settings;
  try {
    settings = resolvePhysicsCommand(o.physics);
  } catch (const std::invalid_argument& e) {
    return reportFailure(io, kName, e.what(), kExitUsage, o.json);
  }
  if (o.progress && !o.physics.on) {
    return reportFailure(io, kName, "--progress needs --physics", kExitUsage, o.json);
  }
  if (o.physics.on) return runPhysicsFit(o, settings, io);
  const model::LinearFit f = model::fitLinearMap(o.params, o.grid);
  if (!f.ok) return reportFailure(io, kName, f.error, kExitNoEquilibrium, o.json);
  if (o.json) {
    printJson(io.out, {{"k", f.map.k},
                       {"B", toJson(f.map.B)},
                       {"rmse_mm", f.rmseMm},
                       {"inputs", f.inputs},
                       {"solved", f.solved},
                       {"seconds", f.seconds}});
  } else {
    printFit(io.out, o, f);
  }
  if (f.solved < f.inputs) {
    io.err << "ballcloth-cli fit: warning: " << f.inputs - f.solved
           << " grid inputs have no equilibrium and were left out of the fit\n";
  }
  return kExitOk;
}

}  // namespace

void addFitCommand(CLI::App& app, Action& action) {
  auto opts = std::make_shared<FitOptions>();
  CLI::App* sub = app.add_subcommand(
      kName, "Fit the linear map Xc0 = k B u over a grid of inputs (docs/model.md section 4)");
  addParamsOptions(*sub, opts->params, false);
  sub->add_option("--range", opts->grid.range, "grid half-width: z1, z2 in [-range, range], mm")
      ->capture_default_str();
  sub->add_option("--step,--grid-step", opts->grid.step,
                  "grid step, mm (must divide 2 * range); with --physics a coarser step settles "
                  "fewer inputs (10 mm: 25, 8 mm: 36)")
      ->capture_default_str();
  sub->add_flag("--json", opts->json, "print one JSON object");
  addPhysicsCommandOptions(*sub, opts->physics);
  sub->add_flag("--progress", opts->progress,
                "with --physics: show the settling's progress on stderr (on by default when stderr "
                "is a terminal)");
  sub->callback([opts, &action] { action = [opts](Io& io) { return runFit(*opts, io); }; });
}

}  // namespace ballcloth::cli
