// ballcloth-cli run: runs a spin or an orbit plan on a hand (simulated, or the serial bench hand),
// records the session and prints the run's summary (device/run/run_controller.h).
#include <cmath>
#include <memory>
#include <string>

#include "app/cli/command.h"
#include "app/common/bench_model_options.h"
#include "app/cli/json_output.h"
#include "app/cli/run_summary_output.h"
#include "device/hand/hand_factory.h"
#include "device/run/run_controller.h"
#include "model/number_text.h"

namespace ballcloth::cli {
namespace {

struct RunCommandOptions {
  bool simulated = false;
  std::string servoPort;
  std::string imuPort;
  double spinDegPerS = std::nan("");  // NaN: not given; the default spin unless --orbit
  std::string orbitType;
  double orbitParam = 0.0;
  double amplitudeMm = 10.0;
  double fHz = device::kDefaultSpinFHz;
  double seconds = 0.0;
  std::string recordDir = "ballcloth-sessions";
  bool json = false;
  bool exact = false;  // plan the input through the exact inverse
  double timeScale = 1.0;
  app::BenchModelCliOptions bench;
  std::uint64_t seed = 1;
  std::string calibrationFile;
  model::Params params;
};

int runRun(const RunCommandOptions& o, Io& io) {
  const auto fail = [&](const std::string& message, int status) {
    return reportFailure(io, "run", message, status, o.json);
  };
  const bool serial = !o.servoPort.empty() || !o.imuPort.empty();
  if (o.simulated == serial) {
    return fail("choose the hand: --simulated, or --servo-port P and --imu-port P", kExitUsage);
  }
  const bool spinGiven = !std::isnan(o.spinDegPerS);
  if (spinGiven && !o.orbitType.empty()) {
    return fail("choose the plan: --spin-deg-s W, or --orbit TYPE --param V", kExitUsage);
  }
  if (auto error = model::validate(o.params)) return fail(*error, kExitUsage);
  device::BenchModel bench;
  try {
    bench = app::resolveBenchModel(o.bench);
  } catch (const std::invalid_argument& e) {
    return fail(e.what(), kExitUsage);
  }
  if (serial && !(bench == device::BenchModel{})) {
    return fail("the bench model options (--bench-preset, --spin-efficiency, ...) are for the "
                "simulated hand",
                kExitUsage);
  }

  device::RunPlan plan;
  plan.fHz = o.fHz;
  if (o.orbitType.empty()) {
    plan.kind = device::PlanKind::kSpin;
    plan.spinDegPerS = spinGiven ? o.spinDegPerS : device::kDefaultSpinDegPerS;
  } else {
    plan.kind = device::PlanKind::kOrbit;
    plan.orbit.type = *model::orbitTypeFromString(o.orbitType);  // checked by CLI11
    plan.orbit.param = o.orbitParam;
    plan.orbit.amplitudeMm = o.amplitudeMm;
    plan.orbit.fHz = o.fHz;
  }
  if (o.exact) plan.inverse = device::InverseKind::kExact;
  if (auto error = device::validate(plan)) return fail(*error, kExitUsage);

  device::HandOptions handOptions;
  handOptions.params = o.params;
  handOptions.kind = o.simulated ? device::HandKind::kSimulated : device::HandKind::kSerial;
  handOptions.simulated.timeScale = o.timeScale;
  device::applyBenchModel(bench, handOptions.simulated);
  handOptions.simulated.imu.seed = o.seed;
  handOptions.serial.servoPort = o.servoPort;
  handOptions.serial.imuPort = o.imuPort;
  if (!o.calibrationFile.empty()) {
    if (o.simulated) return fail("--calibration is for the serial hand", kExitUsage);
    device::dxl::CalibrationLoad loaded = device::dxl::loadCalibration(o.calibrationFile);
    if (!loaded.calibration) return fail(o.calibrationFile + ": " + loaded.error, kExitUsage);
    handOptions.calibration = *loaded.calibration;
  }
  device::HandCreation created = device::createHand(handOptions);
  if (!created.hand) return fail(created.error, kExitUsage);
  device::Hand& hand = *created.hand;
  if (const std::string error = hand.connect(); !error.empty()) {
    return fail("cannot connect the hand: " + error, kExitFailure);
  }

  device::RunOptions runOptions;
  runOptions.params = o.params;
  runOptions.plan = plan;
  runOptions.durationS = o.seconds;
  runOptions.recordParent = o.recordDir;
  runOptions.hand = device::handRecord(handOptions, hand.describe());
  device::RunController controller(hand, runOptions);
  const device::RunSummary summary = controller.runFor();
  hand.disconnect();
  if (controller.state() != device::RunState::kFinished) {
    return fail(
        "the run failed: " + controller.error() +
            (summary.session.empty() ? "" : " (partial recording in " + summary.session + ")"),
        kExitFailure);
  }
  printRunSummary(io.out, summary, o.json);
  return kExitOk;
}

}  // namespace

void addRunCommand(CLI::App& app, Action& action) {
  auto opts = std::make_shared<RunCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "run", "Run a spin or an orbit on a hand, record the session and print the summary");
  sub->add_flag("--simulated", opts->simulated, "use the in-process simulated hand");
  sub->add_option("--servo-port", opts->servoPort, "Dynamixel bus port of the bench hand");
  sub->add_option("--imu-port", opts->imuPort, "IMU port of the bench hand");
  sub->add_option("--calibration", opts->calibrationFile,
                  "serial hand: fingertip calibration JSON (zero ticks, sign, mm per tick)");
  sub->add_option("--spin-deg-s", opts->spinDegPerS,
                  "spin the ball about the vertical, deg/s (the plan without --orbit; default " +
                      model::numberText(device::kDefaultSpinDegPerS) + ")")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--orbit", opts->orbitType, "track an orbit: line, ellipse, lissajous or circle")
      ->check(CLI::IsMember({"line", "ellipse", "lissajous", "circle"}));
  sub->add_option("--param", opts->orbitParam,
                  "orbit parameter: line phi (rad), ellipse eta, lissajous kappa")
      ->capture_default_str();
  sub->add_option("--amplitude", opts->amplitudeMm, "orbit amplitude (circle radius), mm")
      ->capture_default_str();
  sub->add_option("--f", opts->fHz, "frequency of the contact point's cycle, Hz")
      ->capture_default_str();
  sub->add_option("--seconds", opts->seconds, "run time, s")
      ->required()
      ->check(CLI::PositiveNumber);
  sub->add_option("--record-dir", opts->recordDir,
                  "folder for the session folders (each run makes a new one)")
      ->capture_default_str();
  sub->add_flag("--json", opts->json, "print the summary as JSON");
  sub->add_flag("--exact", opts->exact,
                "plan the fingertip input through the exact inverse of the equilibrium map instead "
                "of the linear map (better beyond C = 10 mm)");
  sub->add_option("--time-scale", opts->timeScale,
                  "simulated hand: X times real time, 0 = as fast as it computes")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app::addBenchModelOptions(*sub, opts->bench);
  sub->add_option("--seed", opts->seed, "simulated hand: noise seed")->capture_default_str();
  addParamsOptions(*sub, opts->params);
  sub->callback([opts, &action] { action = [opts](Io& io) { return runRun(*opts, io); }; });
}

}  // namespace ballcloth::cli
