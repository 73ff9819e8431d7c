// ballcloth-cli equilibrium: the static equilibrium Xc0(u) of docs/model.md section 3 for one
// input; with --physics, where the physics bench's ball comes to rest there (physics_statics.h),
// beside the model's.
#include <iomanip>
#include <memory>
#include <stdexcept>

#include "app/cli/command.h"
#include "app/cli/json_output.h"
#include "app/cli/physics_options.h"
#include "device/simulation/physics_statics.h"
#include "model/equilibrium_solver.h"

namespace ballcloth::cli {
namespace {

constexpr const char* kName = "equilibrium";

struct EquilibriumOptions {
  model::Params params;
  Eigen::Vector2d u{0, 0};
  bool json = false;
  PhysicsCommandOptions physics;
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

nlohmann::json physicsJson(const device::PhysicsStatics& s, const model::Equilibrium& model,
                           const device::PhysicsSettings& settings) {
  nlohmann::json j = {{"ok", true},
                      {"plant", "physics"},
                      {"Xc", toJson(s.Xc)},
                      {"xG", toJson(s.xG)},
                      {"stretch_pct", s.stretchPct},
                      {"settle_s", s.settleS},
                      {"cpu_s", s.cpuS},
                      {"settings", device::toJson(settings)},
                      {"note", kPhysicsNote}};
  if (model.ok()) j["model"] = {{"Xc", toJson(model.Xc)}, {"xG", toJson(model.xG)}};
  return j;
}

void printPhysics(std::ostream& out, const model::Params& p, const device::PhysicsStatics& s,
                  const model::Equilibrium& model) {
  out << std::fixed << std::setprecision(3) << "Physics bench at rest for z1 = " << s.u[0]
      << " mm, z2 = " << s.u[1] << " mm, z3 = " << p.z3 << " mm (a = " << p.a << " mm, A = " << p.A
      << " mm, R = " << p.R << " mm)\n"
      << "  contact point Xc      " << formatVector(s.Xc) << " mm (cloth frame)";
  if (model.ok()) out << ", the model's " << formatVector(model.Xc);
  out << "\n  ball centre xG        " << formatVector(s.xG) << " mm";
  if (model.ok()) out << ", the model's " << formatVector(model.xG);
  out << "\n  largest stretch       " << s.stretchPct << " %\n"
      << "  settled in            " << s.settleS << " s simulated, " << s.cpuS << " s CPU\n"
      << "  (" << kPhysicsNote << ")\n";
}

int runPhysicsEquilibrium(const EquilibriumOptions& o, const device::PhysicsSettings& settings,
                          Io& io) {
  const device::PhysicsStatics s = device::settlePhysics(o.params, settings, o.u);
  if (!s.ok) {
    if (!s.failure)
      return reportFailure(io, kName, "physics: did not settle", kExitFailure, o.json);
    return reportFailure(io, kName, s.failure->message, exitStatus(*s.failure), o.json);
  }
  const model::Equilibrium model = model::EquilibriumSolver(o.params).solve(o.u);
  if (o.json) {
    printJson(io.out, physicsJson(s, model, settings));
  } else {
    printPhysics(io.out, o.params, s, model);
  }
  return kExitOk;
}

int runEquilibrium(const EquilibriumOptions& o, Io& io) {
  if (auto error = model::validate(o.params)) {
    return reportFailure(io, kName, *error, kExitUsage, o.json);
  }
  device::PhysicsSettings settings;
  try {
    settings = resolvePhysicsCommand(o.physics);
  } catch (const std::invalid_argument& e) {
    return reportFailure(io, kName, e.what(), kExitUsage, o.json);
  }
  if (o.physics.on) {
    if (!o.u.allFinite()) {
      return reportFailure(io, kName, "--z1 and --z2 must be finite", kExitUsage, o.json);
    }
    return runPhysicsEquilibrium(o, settings, io);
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
  addPhysicsCommandOptions(*sub, opts->physics);
  sub->callback([opts, &action] { action = [opts](Io& io) { return runEquilibrium(*opts, io); }; });
}

}  // namespace ballcloth::cli
