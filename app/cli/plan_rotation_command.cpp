// ballcloth-cli plan-rotation: the circle-based spin plan of docs/model.md section 6, its travel
// check and (P, f) trade-off, and a simulation of the rolling constraint along the planned circle.
// With --exact, also the input through the exact inverse of the equilibrium map
// (model/exact_input_plan.h): its peaks, travel check and interpolation error.
#include <cmath>
#include <iomanip>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "app/cli/json_output.h"
#include "app/common/numeric_options.h"
#include "device/run/run_plan.h"
#include "model/evaluation.h"
#include "model/exact_input_plan.h"
#include "model/rolling.h"
#include "model/spin_plan.h"

namespace ballcloth::cli {
namespace {

constexpr const char* kName = "plan-rotation";
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
// Straight-segment rolling steps per revolution: the simulated angle is off by about
// 0.5 (C/R)^2 (2 pi / 10000)^2 rad per cycle: about 1e-5 deg for C = R.
constexpr int kStepsPerCycle = 10000;

// The defaults are the worked example of docs/model.md section 6 (device/run/run_plan.h):
// 10 deg/s at 0.5 Hz, 80 deg in four cycles.
model::SpinRequest defaultRequest() {
  model::SpinRequest r;
  r.omegaDegPerS = device::kDefaultSpinDegPerS;
  r.fHz = device::kDefaultSpinFHz;
  return r;
}

struct PlanRotationOptions {
  model::SpinRequest request = defaultRequest();
  std::vector<double> B;  // --B, row-major; empty: the ideal B
  int cycles = device::kDefaultSpinCycles;
  bool json = false;
  bool exact = false;
  int exactPoints = 256;
  model::Params params;  // --a, --A for the exact inverse; R is request.R
};

// Rolls the ball round the planned circle from t = 0 for `cycles` revolutions and evaluates the
// spin from the orientations at the cycle boundaries.
model::SpinEvaluation simulate(const model::SpinPlan& plan, int cycles) {
  const double f = plan.request.fHz;
  model::RollingBall ball(plan.request.R, plan.contactAt(0.0));
  model::OrientationSeries series;
  series.tS.push_back(0.0);
  series.Q.push_back(ball.orientation());
  for (int c = 0; c < cycles; ++c) {
    for (int i = 1; i <= kStepsPerCycle; ++i) {
      ball.rollTo(plan.contactAt((c + static_cast<double>(i) / kStepsPerCycle) / f));
    }
    series.tS.push_back((c + 1) / f);
    series.Q.push_back(ball.orientation());
  }
  return model::evaluateSpin(series, f, cycles);
}

std::vector<std::string> warningTexts(const model::SpinPlan& p) {
  std::vector<std::string> out;
  for (const model::SpinWarning& w : p.warnings) out.push_back(model::describe(w));
  return out;
}

nlohmann::json exactJson(const model::ExactPlan& e) {
  const model::ExactPlanReport& r = e.report;
  return {{"points", r.points},
          {"peak_mm", {e.plan->peakMm()(0), e.plan->peakMm()(1)}},
          {"fits", e.plan->fits()},
          {"max_input_error_mm", r.maxInputErrorMm},
          {"max_contact_error_mm", r.maxContactErrorMm},
          {"linear_contact_error_mm", r.linearContactErrorMm},
          {"peak_speed_mm_s", r.peakSpeedMmPerS},
          {"newton_iterations", r.newtonIterations},
          {"seconds", r.seconds}};
}

void printExact(std::ostream& out, const model::ExactPlan& e) {
  const model::ExactPlanReport& r = e.report;
  out << "  exact inverse, " << r.points << " points per period (" << r.seconds * 1e3
      << " ms): z1 peak " << e.plan->peakMm()(0) << " mm, z2 peak " << e.plan->peakMm()(1)
      << " mm: " << (e.plan->fits() ? "fits" : "DOES NOT FIT") << "; peak speed "
      << r.peakSpeedMmPerS << " mm/s\n"
      << std::scientific << std::setprecision(1)
      << "    interpolation at the midpoints: |u - u_exact| <= " << r.maxInputErrorMm
      << " mm, |Xc0(u) - Xcr| <= " << r.maxContactErrorMm << " mm\n"
      << std::fixed << std::setprecision(3)
      << "    the linear input misses the circle by up to " << r.linearContactErrorMm << " mm\n";
}

nlohmann::json planJson(const model::SpinPlan& p, const model::SpinEvaluation& sim, int cycles) {
  nlohmann::json tradeoff = nlohmann::json::array();
  for (const model::TradeoffPoint& t : p.tradeoff) {
    tradeoff.push_back({{"f_hz", t.fHz}, {"P_mm", t.PMm}, {"fits", t.fits}});
  }
  return {
      {"ok", true},
      {"R_mm", p.request.R},
      {"k", p.request.k},
      {"B", toJson(p.request.B)},
      {"omega_deg_s", p.request.omegaDegPerS},
      {"f_hz", p.request.fHz},
      {"C_mm", p.CMm},
      {"P_mm", p.PMm},
      {"amplitudes_mm", {p.amplitudeMm(0), p.amplitudeMm(1)}},
      {"Rc_mm", p.RcMm},
      {"phase1_rad", p.phaseRad(0)},
      {"phase2_rad", p.phaseRad(1)},
      {"dtheta_deg_per_cycle", p.dthetaRadPerCycle * kDegPerRad},
      {"axis_tilt_deg", p.axisTiltRad * kDegPerRad},
      {"travel",
       {{"fits", p.fits},
        {"z_limit_mm", p.request.zLimitMm},
        {"peak_speed_mm_s", p.peakSpeedMmPerS},
        {"speed_limit_mm_s", p.request.maxSpeedMmPerS},
        {"f_min_hz", p.fMinHz},
        {"tradeoff", tradeoff}}},
      {"warnings", warningTexts(p)},
      {"simulated",
       {{"cycles", cycles},
        {"angle_deg", sim.accumulatedAngleRad * kDegPerRad},
        {"axis", toJson(sim.accumulatedAxis)},
        {"mean_rate_deg_s", sim.meanSpinRateRadPerS * kDegPerRad},
        {"net_angle_deg", sim.netAngleRad * kDegPerRad},
        {"net_axis", toJson(sim.netAxis)}}},
  };
}

// Rounding leaves components like -2e-15 that print as "-0.000"; a person should read 0.000.
Eigen::Vector3d withoutNegativeZero(const Eigen::Vector3d& v) {
  return v.unaryExpr([](double x) { return std::abs(x) < 1e-12 ? 0.0 : x; });
}

void printPlan(std::ostream& out, const model::SpinPlan& p, const model::SpinEvaluation& sim,
               int cycles) {
  const auto& r = p.request;
  out << std::fixed << std::setprecision(3);
  out << "Spin plan: " << r.omegaDegPerS << " deg/s counter-clockwise about the vertical\n"
      << "  ball R = " << r.R << " mm, k = " << r.k << ", circle f = " << r.fHz << " Hz\n"
      << "  contact circle C      " << p.CMm
      << " mm (clockwise, seen on the ball as Rc = " << p.RcMm << " mm)\n"
      << "  per revolution        " << p.dthetaRadPerCycle * kDegPerRad << " deg, axis tilted "
      << p.axisTiltRad * kDegPerRad << " deg from the vertical\n"
      << "  input z_i = P_i sin(2 pi f t + phase_i)\n"
      << "    z1: P = " << p.amplitudeMm(0) << " mm, phase = " << p.phaseRad(0) << " rad ("
      << p.phaseRad(0) * kDegPerRad << " deg)\n"
      << "    z2: P = " << p.amplitudeMm(1) << " mm, phase = " << p.phaseRad(1) << " rad ("
      << p.phaseRad(1) * kDegPerRad << " deg)\n";
  out << "  travel |z| <= " << r.zLimitMm << " mm: " << (p.fits ? "fits" : "DOES NOT FIT")
      << "; lowest f for this spin " << p.fMinHz << " Hz\n"
      << "  peak finger speed     " << p.peakSpeedMmPerS << " mm/s (hand limit "
      << r.maxSpeedMmPerS << " mm/s)\n"
      << "  trade-off (f Hz -> P mm):";
  for (const model::TradeoffPoint& t : p.tradeoff) {
    out << "  " << t.fHz << " -> " << t.PMm << (t.fits ? "" : " (too far)");
  }
  out << "\n";
  for (const std::string& w : warningTexts(p)) {
    out << "  warning: " << w << "\n";
  }
  out << "  simulated rolling, " << cycles
      << " cycle(s) from t = 0: " << sim.accumulatedAngleRad * kDegPerRad << " deg about "
      << formatVector(withoutNegativeZero(sim.accumulatedAxis)) << ", mean "
      << sim.meanSpinRateRadPerS * kDegPerRad << " deg/s\n";
}

}  // namespace

void addPlanRotationCommand(CLI::App& app, Action& action) {
  auto opts = std::make_shared<PlanRotationOptions>();
  CLI::App* sub = app.add_subcommand(
      kName,
      "Plan a spin about the vertical: roll the contact point round a circle (docs/model.md 6)");
  sub->add_option("--R", opts->request.R, "ball radius, mm")->capture_default_str();
  sub->add_option("--k", opts->request.k, "gain k of the fitted linear map (see `fit`)")
      ->required();
  sub->add_option("--omega-deg", opts->request.omegaDegPerS,
                  "target spin rate, deg/s, counter-clockwise about the vertical")
      ->capture_default_str();
  sub->add_option("--f", opts->request.fHz, "revolutions of the contact circle per second, Hz")
      ->capture_default_str();
  sub->add_option("--z-limit", opts->request.zLimitMm, "fingertip travel limit |z|, mm")
      ->capture_default_str();
  sub->add_option("--speed-limit", opts->request.maxSpeedMmPerS,
                  "the hand's fingertip speed limit, mm/s (0: no check)")
      ->capture_default_str();
  sub->add_option(
         "--cycles", opts->cycles,
         "cycles to simulate; angle_deg adds the per-cycle rotations, net_angle_deg is the "
         "rotation between the first and last orientation")
      ->check(app::inRange(1, 1000))
      ->capture_default_str();
  sub->add_option(
         "--B", opts->B,
         "a fitted B instead of the ideal one, row-major b11 b12 b21 b22 (as `fit` prints)")
      ->expected(4);
  sub->add_flag("--json", opts->json, "print one JSON object");
  sub->add_flag("--exact", opts->exact,
                "also plan the input through the exact inverse of the equilibrium map, from k and "
                "B as the start (needs the geometry: --a, --A, --R)");
  sub->add_option("--exact-points", opts->exactPoints, "exact inverses per period")
      ->check(app::inRange(8, 65536))
      ->capture_default_str();
  sub->add_option("--a", opts->params.a, "fingertip triangle side, mm (--exact)")
      ->capture_default_str();
  sub->add_option("--A", opts->params.A, "cloth triangle side, mm (--exact)")
      ->capture_default_str();
  sub->callback([opts, &action] {
    action = [opts](Io& io) {
      model::SpinRequest request = opts->request;
      if (!opts->B.empty()) {
        request.B << opts->B[0], opts->B[1], opts->B[2], opts->B[3];
      }
      const model::SpinPlan plan = model::planSpin(request);
      if (!plan.ok) return reportFailure(io, kName, plan.error, kExitUsage, opts->json);
      std::optional<model::ExactPlan> exact;
      if (opts->exact) {
        model::Params params = opts->params;
        params.R = request.R;
        if (auto error = model::validate(params)) {
          return reportFailure(io, kName, *error, kExitUsage, opts->json);
        }
        model::ExactPlanOptions options;
        options.points = opts->exactPoints;
        exact = model::planExactInput(plan.orbit(), model::LinearMap{request.k, request.B}, params,
                                      request.zLimitMm, options);
        if (!exact->ok) {
          return reportFailure(io, kName, "exact inverse: " + exact->error,
                               exact->status == model::ExactPlanStatus::kInvalidInput
                                   ? kExitUsage
                                   : kExitNoEquilibrium,
                               opts->json);
        }
      }
      const model::SpinEvaluation sim = simulate(plan, opts->cycles);
      if (opts->json) {
        nlohmann::json j = planJson(plan, sim, opts->cycles);
        if (exact) j["exact"] = exactJson(*exact);
        printJson(io.out, j);
      } else {
        printPlan(io.out, plan, sim, opts->cycles);
        if (exact) printExact(io.out, *exact);
      }
      return kExitOk;
    };
  });
}

}  // namespace ballcloth::cli
