// Figures of the physics bench (MuJoCo's ball on the lattice cloth, device/simulation/physics_*),
// which docs/model.md quotes: its speed against real time for each preset, its statics against
// the quasi-static model over a grid, and the open-loop worked example (10 deg/s at 0.5 Hz,
// 4 cycles, linear inverse). CPU time of the benchmark's thread, not wall time: the simulated
// hand steps the plant every 1 ms of simulated time, so cpu_ms_per_sim_ms <= 0.6 leaves room for
// its servos, IMU and the GUI beside it on one core.
//
// The convergence study (each setting halved or doubled, the same figures) takes tens of minutes,
// so it is registered only when the environment sets BALLCLOTH_PHYSICS_STUDY=1:
//   BALLCLOTH_PHYSICS_STUDY=1 ballcloth-bench --benchmark_filter=PhysicsConvergence
// A physics bench is a model, not data: none of these figures is a measurement of the real bench.
#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include "device/simulation/physics_ball.h"
#include "device/simulation/physics_statics.h"
#include "model/equilibrium_solver.h"
#include "model/linear_map.h"
#include "model/spin_plan.h"

namespace ballcloth::device {
namespace {

constexpr double kStepS = 0.001;  // the simulated hand's control period

double threadCpuS() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The worked example's plan: 10 deg/s at 0.5 Hz through the model's fitted linear inverse.
model::SpinPlan workedExamplePlan() {
  const model::Params p;
  const model::LinearFit fit = model::fitLinearMap(p);
  model::SpinRequest request;
  request.R = p.R;
  request.k = fit.map.k;
  request.B = fit.map.B;
  request.omegaDegPerS = 10.0;
  request.fHz = 0.5;
  return model::planSpin(request);
}

struct WorkedExample {
  bool ok = false;
  double rotationDeg = 0.0;
  Eigen::Vector3d axis{0, 0, 0};
  double spinDeg = 0.0;   // the net rotation's twist about the vertical (swing-twist)
  double twistDeg = 0.0;  // integral of omega_z: the spin the model excludes by plan
  double circleMm = 0.0;  // mean distance of Xc from its mean over the last three cycles
  double rollingMmPerS = 0.0;
  double slipMedianMmPerS = 0.0;
  double slipP95MmPerS = 0.0;
  double cpuPerSimMs = 0.0;
};

// The plant starts at rest at the plan's first input and follows it for `cycles` cycles at 1 ms
// steps. The net rotation is Q(end) Q(0)^-1 with Q(0) = 1.
WorkedExample runWorkedExample(const PhysicsSettings& s, double cycles = 4.0) {
  WorkedExample out;
  const model::SpinPlan plan = workedExamplePlan();
  PhysicsBallCreation created = PhysicsBall::create(model::Params{}, s, plan.inputAt(0.0));
  if (!created.ok()) return out;
  PhysicsBall& ball = *created.ball;
  const int steps = static_cast<int>(std::lround(cycles / plan.request.fHz / kStepS));
  const int skip = static_cast<int>(std::lround(1.0 / plan.request.fHz / kStepS));
  std::vector<Eigen::Vector2d> contacts;
  std::vector<double> slip;
  double rolled = 0.0;
  Eigen::Vector2d previous = ball.contactMm();
  const double cpu0 = threadCpuS();
  for (int k = 1; k <= steps; ++k) {
    if (!ball.step(kStepS, plan.inputAt(k * kStepS))) return out;
    out.twistDeg += ball.omegaBase().z() * kStepS * 180.0 / std::numbers::pi;
    const Eigen::Vector2d Xc = ball.contactMm();
    rolled += (Xc - previous).norm();
    previous = Xc;
    if (k > skip) {
      contacts.push_back(Xc);
      slip.push_back(ball.slipMmPerS().norm());
    }
  }
  out.cpuPerSimMs = (threadCpuS() - cpu0) / (steps * kStepS);
  const Eigen::AngleAxisd turned(ball.orientation());
  out.rotationDeg = turned.angle() * 180.0 / std::numbers::pi;
  out.axis = turned.axis();
  const Eigen::Quaterniond q = ball.orientation();
  out.spinDeg = std::remainder(2.0 * std::atan2(q.z(), q.w()), 2.0 * std::numbers::pi) * 180.0 /
                std::numbers::pi;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const auto& c : contacts) centre += c;
  centre /= static_cast<double>(contacts.size());
  for (const auto& c : contacts) out.circleMm += (c - centre).norm();
  out.circleMm /= static_cast<double>(contacts.size());
  out.rollingMmPerS = rolled / (steps * kStepS);
  std::sort(slip.begin(), slip.end());
  out.slipMedianMmPerS = slip[slip.size() / 2];
  out.slipP95MmPerS = slip[slip.size() * 95 / 100];
  out.ok = true;
  return out;
}

struct StaticsFigures {
  bool ok = false;
  double meanXcMm = 0.0;
  double maxXcMm = 0.0;
  double maxDirectionDeg = 0.0;
  double meanZgMm = 0.0;
  double maxZgMm = 0.0;
  double k = 0.0;
  double rmseMm = 0.0;
  double meanSettleS = 0.0;
  double meanStretchPct = 0.0;
  double cpuS = 0.0;
};

// The physics fit over a grid against the model's equilibria at the same inputs.
StaticsFigures measureStatics(const PhysicsSettings& s, const model::Grid& grid) {
  StaticsFigures out;
  const model::Params p;
  const model::EquilibriumSolver solver(p);
  PhysicsFitOptions options;
  options.grid = grid;
  const PhysicsFit fit = fitPhysicsLinearMap(p, s, options);
  if (!fit.fit.ok) return out;
  int n = 0;
  for (const PhysicsStatics& point : fit.points) {
    if (!point.ok) continue;
    const model::Equilibrium eq = solver.solve(point.u);
    const double dXc = (point.Xc - eq.Xc).norm();
    const double dZg = std::abs(point.xG.z() - eq.xG.z());
    out.meanXcMm += dXc;
    out.maxXcMm = std::max(out.maxXcMm, dXc);
    out.meanZgMm += dZg;
    out.maxZgMm = std::max(out.maxZgMm, dZg);
    out.meanSettleS += point.settleS;
    out.meanStretchPct += point.stretchPct;
    if (eq.Xc.norm() > 1e-6) {
      const double turn =
          std::remainder(std::atan2(point.Xc.y(), point.Xc.x()) - std::atan2(eq.Xc.y(), eq.Xc.x()),
                         2.0 * std::numbers::pi);
      out.maxDirectionDeg =
          std::max(out.maxDirectionDeg, std::abs(turn) * 180.0 / std::numbers::pi);
    }
    ++n;
  }
  out.meanXcMm /= n;
  out.meanZgMm /= n;
  out.meanSettleS /= n;
  out.meanStretchPct /= n;
  out.k = fit.fit.map.k;
  out.rmseMm = fit.fit.rmseMm;
  out.cpuS = fit.cpuS;
  out.ok = true;
  return out;
}

void report(benchmark::State& state, const StaticsFigures& s) {
  state.counters["dXc_mean_mm"] = s.meanXcMm;
  state.counters["dXc_max_mm"] = s.maxXcMm;
  state.counters["dir_max_deg"] = s.maxDirectionDeg;
  state.counters["dzG_mean_mm"] = s.meanZgMm;
  state.counters["dzG_max_mm"] = s.maxZgMm;
  state.counters["k"] = s.k;
  state.counters["rmse_mm"] = s.rmseMm;
  state.counters["settle_s"] = s.meanSettleS;
  state.counters["stretch_pct"] = s.meanStretchPct;
  state.counters["fit_cpu_s"] = s.cpuS;
}

void report(benchmark::State& state, const WorkedExample& w) {
  state.counters["rotation_deg"] = w.rotationDeg;
  state.counters["axis_z"] = w.axis.z();
  state.counters["spin_deg"] = w.spinDeg;
  state.counters["twist_deg"] = w.twistDeg;
  state.counters["circle_mm"] = w.circleMm;
  state.counters["slip_med_mm_s"] = w.slipMedianMmPerS;
  state.counters["slip_p95_mm_s"] = w.slipP95MmPerS;
  state.counters["cpu_ms_per_sim_ms"] = w.cpuPerSimMs;
}

// Simulated time against CPU time along the worked example's plan, per preset (arg: index into
// physicsPresetNames()). Each iteration is 100 steps of 1 ms.
void BM_PhysicsRealTime(benchmark::State& state) {
  const char* name = physicsPresetNames()[static_cast<std::size_t>(state.range(0))];
  state.SetLabel(name);
  const model::SpinPlan plan = workedExamplePlan();
  PhysicsBallCreation created =
      PhysicsBall::create(model::Params{}, *physicsPreset(name), plan.inputAt(0.0));
  if (!created.ok()) {
    state.SkipWithError(created.failure.message.c_str());
    return;
  }
  PhysicsBall& ball = *created.ball;
  int k = 0;
  double cpuS = 0.0;
  for (auto _ : state) {
    const double cpu0 = threadCpuS();
    for (int i = 0; i < 100; ++i) {
      ++k;
      if (!ball.step(kStepS, plan.inputAt(k * kStepS))) {
        state.SkipWithError(ball.failure()->message.c_str());
        return;
      }
    }
    cpuS += threadCpuS() - cpu0;
  }
  const double simS = k * kStepS;
  state.counters["cpu_ms_per_sim_ms"] = cpuS / simS;
  state.counters["real_time_factor"] = simS / cpuS;
  state.counters["nodes"] = static_cast<double>(ball.lattice().nodes().size());
  state.counters["members"] = static_cast<double>(ball.lattice().members().size());
}
BENCHMARK(BM_PhysicsRealTime)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The open-loop worked example on the default settings (the model predicts 80 deg, the paper
// measured 36 deg).
void BM_PhysicsWorkedExample(benchmark::State& state) {
  WorkedExample w;
  for (auto _ : state) w = runWorkedExample(PhysicsSettings{});
  if (!w.ok) state.SkipWithError("the worked example failed");
  report(state, w);
}
BENCHMARK(BM_PhysicsWorkedExample)->Iterations(1)->Unit(benchmark::kSecond);

// The statics over the 25-input grid (z1, z2 in {-20, -10, ..., 20}) on the default settings.
void BM_PhysicsStatics(benchmark::State& state) {
  StaticsFigures s;
  for (auto _ : state) s = measureStatics(PhysicsSettings{}, model::Grid{20.0, 10.0});
  if (!s.ok) state.SkipWithError("the physics fit failed");
  report(state, s);
}
BENCHMARK(BM_PhysicsStatics)->Iterations(1)->Unit(benchmark::kSecond);

// The convergence study: one setting changed (halved where that refines, doubled where doubling
// does, the tolerance a hundredfold), statics over the 25-input grid and the worked example.
struct Variation {
  const char* name;
  PhysicsSetting setting;
  double factor;
};

constexpr Variation kVariations[] = {
    {"default", PhysicsSetting::kTimestep, 1.0},
    {"timestep_halved", PhysicsSetting::kTimestep, 0.5},
    {"lattice_divisions_doubled", PhysicsSetting::kLatticeDivisions, 2.0},
    {"member_shells_halved", PhysicsSetting::kMemberShells, 0.5},
    {"solver_iterations_doubled", PhysicsSetting::kSolverIterations, 2.0},
    {"solver_tolerance_divided_by_100", PhysicsSetting::kSolverTolerance, 0.01},
    {"sliding_friction_halved", PhysicsSetting::kSlidingFriction, 0.5},
    {"sliding_friction_doubled", PhysicsSetting::kSlidingFriction, 2.0},
    {"torsional_friction_halved", PhysicsSetting::kTorsionalFriction, 0.5},
    {"cloth_mass_halved", PhysicsSetting::kClothMass, 0.5},
    {"node_damping_halved", PhysicsSetting::kNodeDamping, 0.5},
    {"node_armature_halved", PhysicsSetting::kNodeArmature, 0.5},
    {"constraint_time_constant_halved", PhysicsSetting::kConstraintTimeConstant, 0.5},
    {"constraint_impedance_closer_to_1", PhysicsSetting::kConstraintImpedance, -0.5},
    {"ball_inertia_factor_halved", PhysicsSetting::kBallInertiaFactor, 0.5},
    {"settle_damping_halved", PhysicsSetting::kSettleDamping, 0.5},
};

PhysicsSettings varied(const Variation& v) {
  PhysicsSettings s;
  const double now = value(s, v.setting);
  // The impedance's distance from 1 is what halves.
  setValue(s, v.setting, v.factor < 0.0 ? 1.0 - (1.0 - now) * -v.factor : now * v.factor);
  return s;
}

void BM_PhysicsConvergence(benchmark::State& state, Variation v) {
  const PhysicsSettings s = varied(v);
  if (auto e = validate(s)) {
    state.SkipWithError(e->c_str());
    return;
  }
  StaticsFigures statics;
  WorkedExample worked;
  for (auto _ : state) {
    statics = measureStatics(s, model::Grid{20.0, 10.0});
    worked = runWorkedExample(s);
  }
  if (!statics.ok || !worked.ok) state.SkipWithError("the physics failed");
  report(state, statics);
  report(state, worked);
}

[[maybe_unused]] const bool kStudyRegistered = [] {
  const char* study = std::getenv("BALLCLOTH_PHYSICS_STUDY");
  if (!study || std::string(study) != "1") return false;
  for (const Variation& v : kVariations) {
    benchmark::RegisterBenchmark((std::string("BM_PhysicsConvergence/") + v.name).c_str(),
                                 &BM_PhysicsConvergence, v)
        ->Iterations(1)
        ->Unit(benchmark::kSecond);
  }
  return true;
}();

}  // namespace
}  // namespace ballcloth::device
