// ballcloth-cli orbit: a reference orbit of docs/model.md sections 6 and 7 sampled in time, with
// the anchor input planned for it through the bench's fitted linear map, as CSV for scripts and
// plots.
#include <iomanip>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "app/cli/json_output.h"
#include "model/input_plan.h"
#include "model/linear_map.h"
#include "model/orbit.h"

namespace ballcloth::cli {
namespace {

struct OrbitOptions {
  std::string type;
  model::Orbit orbit;
  model::Params params;
  double seconds = 4.0;
  double rateHz = 50.0;
  double zLimitMm = 20.0;
};

int runOrbit(const OrbitOptions& o, Io& io) {
  const auto fail = [&](const std::string& message, int status) {
    return reportFailure(io, "orbit", message, status, false);
  };
  const auto type = model::orbitTypeFromString(o.type);
  if (!type) {
    return fail("unknown orbit type '" + o.type + "'", kExitUsage);
  }
  model::Orbit orbit = o.orbit;
  orbit.type = *type;
  if (auto error = model::validate(orbit)) {
    return fail(*error, kExitUsage);
  }
  if (auto error = model::validate(o.params)) {
    return fail(*error, kExitUsage);
  }

  const model::LinearFit fit = model::fitLinearMap(o.params);
  if (!fit.ok) {
    return fail("cannot fit the linear map: " + fit.error, kExitNoEquilibrium);
  }

  std::vector<model::InputSample> samples;
  try {
    const model::InputPlan plan(orbit, fit.map, o.zLimitMm);
    if (!plan.fits()) {
      io.err << "ballcloth-cli orbit: warning: " << plan.travelMessage() << "\n";
    }
    samples = plan.sample(o.seconds, o.rateHz);
  } catch (const std::invalid_argument& e) {
    return fail(e.what(), kExitUsage);
  }
  // Adding +0.0 turns the -0 of e.g. -C sin(0) into 0, which reads better in a table.
  const auto clean = [](double v) { return v + 0.0; };
  // Enough digits that a 1 kHz time column and micrometre positions survive a round trip.
  io.out << std::setprecision(10) << "t_s,Xcr_mm,Ycr_mm,z1_mm,z2_mm\n";
  for (const model::InputSample& s : samples) {
    io.out << clean(s.tS) << ',' << clean(s.XcrMm.x()) << ',' << clean(s.XcrMm.y()) << ','
           << clean(s.uMm.x()) << ',' << clean(s.uMm.y()) << '\n';
  }
  return kExitOk;
}

}  // namespace

void addOrbitCommand(CLI::App& app, Action& action) {
  auto opts = std::make_shared<OrbitOptions>();
  CLI::App* sub = app.add_subcommand(
      "orbit",
      "Sample a reference orbit and its planned input (CSV: t_s, Xcr_mm, Ycr_mm, z1_mm, z2_mm)");
  sub->add_option("--type", opts->type, "line, ellipse, lissajous or circle")
      ->required()
      ->check(CLI::IsMember({"line", "ellipse", "lissajous", "circle"}));
  sub->add_option("--param", opts->orbit.param,
                  "line: phi (rad); ellipse: eta; lissajous: kappa; circle: unused")
      ->capture_default_str();
  sub->add_option("--amplitude", opts->orbit.amplitudeMm, "orbit amplitude (circle radius), mm")
      ->capture_default_str();
  sub->add_option("--f", opts->orbit.fHz, "orbit frequency, Hz")->capture_default_str();
  sub->add_option("--seconds", opts->seconds, "duration to sample, s")->capture_default_str();
  sub->add_option("--rate-hz", opts->rateHz, "samples per second, Hz")->capture_default_str();
  sub->add_option("--z-limit", opts->zLimitMm, "fingertip travel limit |z|, mm (warns beyond it)")
      ->capture_default_str();
  addParamsOptions(*sub, opts->params);
  sub->callback([opts, &action] { action = [opts](Io& io) { return runOrbit(*opts, io); }; });
}

}  // namespace ballcloth::cli
