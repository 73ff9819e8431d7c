// ballcloth-cli inverse: the input u for a desired contact point Xc, by the linear inverse
// u = (1/k) B^-1 Xc of the fitted map or, with --exact, by Newton on the full model
// (docs/model.md section 4).
#include <iomanip>
#include <memory>

#include "app/cli/command.h"
#include "app/cli/json_output.h"
#include "model/equilibrium_solver.h"
#include "model/exact_inverse.h"
#include "model/linear_map.h"

namespace ballcloth::cli {
namespace {

constexpr const char* kName = "inverse";

struct InverseOptions {
  model::Params params;
  Eigen::Vector2d Xc{0, 0};
  bool exact = false;
  bool json = false;
};

struct InverseAnswer {
  Eigen::Vector2d u;
  Eigen::Vector2d XcAchieved;
  int iterations = 0;
};

int runInverse(const InverseOptions& o, Io& io) {
  if (auto error = model::validate(o.params)) {
    return reportFailure(io, kName, *error, kExitUsage, o.json);
  }
  if (!o.Xc.allFinite()) {
    return reportFailure(io, kName, "the target Xc must be finite", kExitUsage, o.json);
  }
  const model::LinearFit fit = model::fitLinearMap(o.params);
  if (!fit.ok) {
    return reportFailure(io, kName, "cannot fit the linear map: " + fit.error, kExitNoEquilibrium,
                         o.json);
  }
  const model::EquilibriumSolver solver(o.params);
  InverseAnswer answer;
  if (o.exact) {
    const model::ExactInverse inv = model::exactInverse(solver, fit.map, o.Xc);
    if (!inv.ok) return reportFailure(io, kName, inv.error, kExitNoEquilibrium, o.json);
    answer = {inv.u, inv.XcAchieved, inv.iterations};
  } else {
    answer.u = fit.map.inverse(o.Xc);
    const model::Equilibrium e = solver.solve(answer.u);
    if (!e.ok()) {
      return reportFailure(io, kName, "no equilibrium at the linear inverse: " + e.reason,
                           kExitNoEquilibrium, o.json);
    }
    answer.XcAchieved = e.Xc;
  }
  const double missMm = (answer.XcAchieved - o.Xc).norm();
  if (o.json) {
    nlohmann::json j = {{"u", toJson(answer.u)},
                        {"Xc_achieved", toJson(answer.XcAchieved)},
                        {"Xc_target", toJson(o.Xc)},
                        {"error_mm", missMm},
                        {"method", o.exact ? "exact" : "linear"},
                        {"k", fit.map.k},
                        {"B", toJson(fit.map.B)}};
    if (o.exact) j["iterations"] = answer.iterations;
    printJson(io.out, j);
  } else {
    io.out << std::fixed << std::setprecision(4) << (o.exact ? "Exact" : "Linear")
           << " inverse for Xc = " << formatVector(o.Xc) << " mm (a = " << o.params.a
           << " mm, A = " << o.params.A << " mm, R = " << o.params.R << " mm)\n"
           << "  input u = (z1, z2)    " << formatVector(answer.u, 4) << " mm\n"
           << "  achieved Xc0(u)       " << formatVector(answer.XcAchieved, 4) << " mm ("
           << std::scientific << std::setprecision(2) << missMm << " mm off)\n";
    if (o.exact) io.out << "  Newton iterations     " << answer.iterations << "\n";
  }
  return kExitOk;
}

}  // namespace

void addInverseCommand(CLI::App& app, Action& action) {
  auto opts = std::make_shared<InverseOptions>();
  CLI::App* sub = app.add_subcommand(
      kName, "Fingertip heights u that put the contact point at Xc (docs/model.md section 4)");
  addParamsOptions(*sub, opts->params, false);
  sub->add_option("--X", opts->Xc[0], "target contact point Xc, mm")->required();
  sub->add_option("--Y", opts->Xc[1], "target contact point Yc, mm")->required();
  sub->add_flag("--exact", opts->exact,
                "solve the full model for u (Newton from the linear inverse) instead of using the "
                "fitted linear map");
  sub->add_flag("--json", opts->json, "print one JSON object");
  sub->callback([opts, &action] { action = [opts](Io& io) { return runInverse(*opts, io); }; });
}

}  // namespace ballcloth::cli
