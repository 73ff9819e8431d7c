// ballcloth-cli equilibrium: the static equilibrium Xc0(u) of docs/model.md section 3 for one
// input.
#include <iomanip>
#include <memory>

#include "app/cli/command.h"
#include "app/cli/json_output.h"
#include "model/equilibrium_solver.h"

namespace ballcloth::cli {
namespace {

constexpr const char* kName = "equilibrium";

struct EquilibriumOptions {
  model::Params params;
  Eigen::Vector2d u{0, 0};
  bool json = false;
};

nlohmann::json equilibriumJson(const model::Equilibrium& e) {
  return {{"ok", true},
          {"Xc", toJson(e.Xc)},
          {"xG", toJson(e.xG)},
          {"l", toJson(e.l)},
          {"gamma", toJson(e.gamma)},
          {"iterations", e.iterations},
          {"tension_N", toJson(e.tensionN)},
          {"max_residual_mm", e.maxResidualMm}};
}

void printEquilibrium(std::ostream& out, const model::Params& p, const model::Equilibrium& e) {
  out << std::fixed << std::setprecision(3) << "Equilibrium for z1 = " << e.u[0]
      << " mm, z2 = " << e.u[1] << " mm, z3 = " << p.z3 << " mm (a = " << p.a << " mm, A = " << p.A
      << " mm, R = " << p.R << " mm)\n"
      << "  contact point Xc      " << formatVector(e.Xc) << " mm (cloth frame)\n"
      << "  ball centre xG        " << formatVector(e.xG) << " mm\n"
      << "  cloth lengths l       " << formatVector(e.l) << " mm\n"
      << "  wrap angles gamma     " << formatVector(e.gamma, 4) << " rad\n"
      << "  strand tensions       " << formatVector(e.tensionN, 4) << " N\n"
      << std::scientific << std::setprecision(1) << "  Newton iterations     " << e.iterations
      << ", largest constraint residual " << e.maxResidualMm << " mm\n";
}

int runEquilibrium(const EquilibriumOptions& o, Io& io) {
  if (auto error = model::validate(o.params)) {
    return reportFailure(io, kName, *error, kExitUsage, o.json);
  }
  const model::Equilibrium e = model::EquilibriumSolver(o.params).solve(o.u);
  if (e.status == model::EquilibriumStatus::kInvalidInput) {
    return reportFailure(io, kName, e.reason, kExitUsage, o.json);
  }
  if (!e.ok()) {
    return reportFailure(io, kName, "no equilibrium: " + e.reason, kExitNoEquilibrium, o.json);
  }
  if (o.json) {
    printJson(io.out, equilibriumJson(e));
  } else {
    printEquilibrium(io.out, o.params, e);
  }
  return kExitOk;
}

}  // namespace

void addEquilibriumCommand(CLI::App& app, Action& action) {
  auto opts = std::make_shared<EquilibriumOptions>();
  CLI::App* sub = app.add_subcommand(
      kName, "Static equilibrium of the ball for fingertip heights z1, z2 (docs/model.md 3)");
  addParamsOptions(*sub, opts->params, true);
  sub->add_option("--z1", opts->u[0], "height of fingertip 1 (front left), mm")->required();
  sub->add_option("--z2", opts->u[1], "height of fingertip 2 (front right), mm")->required();
  sub->add_flag("--json", opts->json, "print one JSON object");
  sub->callback([opts, &action] { action = [opts](Io& io) { return runEquilibrium(*opts, io); }; });
}

}  // namespace ballcloth::cli
