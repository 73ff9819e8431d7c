// ballcloth-cli fit: the linear map Xc0 = k B u fitted over the input grid (docs/model.md section
// 4).
#include <iomanip>
#include <memory>

#include "app/cli/command.h"
#include "app/cli/json_output.h"
#include "model/linear_map.h"

namespace ballcloth::cli {
namespace {

constexpr const char* kName = "fit";

struct FitOptions {
  model::Params params;
  model::Grid grid;
  bool json = false;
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

int runFit(const FitOptions& o, Io& io) {
  if (auto error = model::validate(o.params)) {
    return reportFailure(io, kName, *error, kExitUsage, o.json);
  }
  if (auto error = model::validate(o.grid)) {
    return reportFailure(io, kName, *error, kExitUsage, o.json);
  }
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
  sub->add_option("--step", opts->grid.step, "grid step, mm (must divide 2 * range)")
      ->capture_default_str();
  sub->add_flag("--json", opts->json, "print one JSON object");
  sub->callback([opts, &action] { action = [opts](Io& io) { return runFit(*opts, io); }; });
}

}  // namespace ballcloth::cli
