// ballcloth-cli run: runs a spin, an orbit or an excitation plan on a hand (simulated, or the
// serial bench hand), records the session and prints the run's summary
// (device/run/run_controller.h). --identified pre-compensates the plan with a model that
// `ballcloth-cli identify --out` saved.
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "app/cli/json_output.h"
#include "app/cli/run_summary_output.h"
#include "app/common/bench_model_options.h"
#include "app/common/numeric_options.h"
#include "device/hand/bench_profile.h"
#include "device/hand/hand_factory.h"
#include "device/run/feedback_options.h"
#include "device/run/run_controller.h"
#include "device/transport/port_list.h"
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
  bool exact = false;   // plan the input through the exact inverse
  bool excite = false;  // the excitation plan for identification
  std::string identifiedFile;
  std::vector<double> linearMap;  // k, B row-major; empty: fitted at the start
  double timeScale = 1.0;
  app::BenchModelCliOptions bench;
  std::uint64_t seed = 1;
  std::string calibrationFile;
  std::string profileFile;
  bool geometryGiven = false;  // --a, --A or --R on the command line: they win over the profile's
  model::Params params;
  device::FeedbackOptions feedback;
  std::string trackBy = "fused";
  std::string learnFrom = "fused";
  double learnLagS = std::nan("");  // NaN: not given (the identified model's, else 0)
};

int runRun(const RunCommandOptions& o, Io& io) {
  const auto fail = [&](const std::string& message, int status) {
    return reportFailure(io, "run", message, status, o.json);
  };
  std::optional<device::BenchProfile> profile;
  if (!o.profileFile.empty()) {
    if (o.simulated) return fail("--profile is for the serial hand", kExitUsage);
    if (!o.calibrationFile.empty()) {
      return fail("choose one of --profile and --calibration (a profile holds the calibration)",
                  kExitUsage);
    }
    device::ProfileLoad loaded = device::loadBenchProfile(o.profileFile);
    if (!loaded.profile) return fail(loaded.error, kExitUsage);
    if (!loaded.note.empty()) io.err << "ballcloth-cli run: " << loaded.note << "\n";
    profile = std::move(loaded.profile);
  }
  const bool serial = !o.servoPort.empty() || !o.imuPort.empty() || profile.has_value();
  if (o.simulated == serial) {
    return fail("choose the hand: --simulated, or --servo-port P and --imu-port P", kExitUsage);
  }
  const bool spinGiven = !std::isnan(o.spinDegPerS);
  if ((spinGiven ? 1 : 0) + (o.orbitType.empty() ? 0 : 1) + (o.excite ? 1 : 0) > 1) {
    return fail("choose the plan: --spin-deg-s W, --orbit TYPE --param V, or --excite", kExitUsage);
  }
  if (o.excite && o.exact) return fail("--exact has no meaning for --excite", kExitUsage);
  device::HandOptions handOptions;
  handOptions.params = o.params;
  handOptions.serial.servoPort = o.servoPort;
  handOptions.serial.imuPort = o.imuPort;
  if (profile) {
    device::applyBenchProfile(*profile, device::listPorts(), !o.geometryGiven, handOptions);
  }
  const model::Params params = handOptions.params;
  if (auto error = model::validate(params)) return fail(*error, kExitUsage);
  const app::BenchModelResolve resolved = app::resolveBenchModelFor(o.bench, !serial);
  if (!resolved.error.empty()) return fail(resolved.error, kExitUsage);
  const device::BenchModel& bench = resolved.model;

  device::RunPlan plan;
  plan.fHz = o.fHz;
  if (o.excite) {
    plan.kind = device::PlanKind::kExcite;
  } else if (o.orbitType.empty()) {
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
  device::FeedbackOptions feedback = o.feedback;
  feedback.learnFrom = *device::contactEstimateFromString(o.learnFrom);  // checked by CLI11
  if (!std::isnan(o.learnLagS)) feedback.learnLagS = o.learnLagS;
  if (auto error = device::validate(feedback, plan)) return fail(*error, kExitUsage);

  std::optional<model::LinearMap> map;
  if (!o.linearMap.empty()) {
    if (!o.identifiedFile.empty()) {
      return fail("choose one of --linear-map and --identified (an identified model has its map)",
                  kExitUsage);
    }
    model::LinearMap m;
    m.k = o.linearMap[0];
    m.B << o.linearMap[1], o.linearMap[2], o.linearMap[3], o.linearMap[4];
    if (!(m.k > 0.0) || !(std::abs(m.B.determinant()) > 1e-9)) {
      return fail("--linear-map: k must be positive and B invertible", kExitUsage);
    }
    map = m;
  }
  std::optional<device::IdentifiedModel> identified;
  if (!o.identifiedFile.empty()) {
    try {
      identified = device::loadIdentifiedModel(o.identifiedFile);
    } catch (const std::runtime_error& e) {
      return fail(std::string("--identified: ") + e.what(), kExitUsage);
    }
  }
  handOptions.kind = o.simulated ? device::HandKind::kSimulated : device::HandKind::kSerial;
  handOptions.simulated.timeScale = o.timeScale;
  device::applyBenchModel(bench, handOptions.simulated);
  handOptions.simulated.imu.seed = o.seed;
  if (!o.calibrationFile.empty()) {
    if (o.simulated) return fail("--calibration is for the serial hand", kExitUsage);
    device::dxl::CalibrationLoad loaded = device::dxl::loadCalibration(o.calibrationFile);
    if (!loaded.calibration) return fail(o.calibrationFile + ": " + loaded.error, kExitUsage);
    handOptions.calibration = *loaded.calibration;
  }
  device::HandCreation created = device::createHand(handOptions);
  if (!created.hand) return fail(created.failure.message, kExitUsage);
  device::Hand& hand = *created.hand;
  if (const device::ConnectFailure f = hand.connect(); !f.ok()) {
    return fail("cannot connect the hand: " + f.message, kExitFailure);
  }

  device::RunOptions runOptions;
  runOptions.params = params;
  runOptions.plan = plan;
  runOptions.durationS = o.seconds;
  runOptions.identified = identified;
  runOptions.map = map;
  runOptions.recordParent = o.recordDir;
  runOptions.hand = device::handRecord(handOptions, hand.describe());
  runOptions.feedback = feedback;
  runOptions.trackBy = *device::contactEstimateFromString(o.trackBy);  // checked by CLI11
  runOptions.feedback.maxSpeedMmPerS = handOptions.safety.maxSpeedMmPerS;
  device::RunController controller(hand, runOptions);
  const device::RunSummary summary = controller.runFor();
  hand.disconnect();
  if (controller.state() != device::RunState::kFinished) {
    // With --json the failure goes out as data too, for the sweep that started this run and the
    // GUI behind it (device/run/sweep_failure.h).
    return reportFailure(
        io, "run",
        "the run failed: " + controller.error() +
            (summary.session.empty() ? "" : " (partial recording in " + summary.session + ")"),
        kExitFailure, o.json, {{"failure", device::toJson(controller.failure())}});
  }
  printRunSummary(io.out, summary, o.json);
  if (o.simulated && !o.json && bench.plant == device::PlantKind::kPhysics) {
    io.out << "bench:             the physics bench (MuJoCo's ball on a lattice cloth): a model, "
              "not data\n";
  }
  return kExitOk;
}

}  // namespace

void addRunCommand(CLI::App& app, Action& action) {
  auto opts = std::make_shared<RunCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "run",
      "Run a spin, an orbit or an excitation on a hand, record the session and print the summary");
  sub->add_flag("--simulated", opts->simulated, "use the in-process simulated hand");
  sub->add_option("--servo-port", opts->servoPort, "Dynamixel bus port of the bench hand");
  sub->add_option("--imu-port", opts->imuPort, "IMU port of the bench hand");
  sub->add_option("--calibration", opts->calibrationFile,
                  "serial hand: fingertip calibration JSON (zero ticks, sign, mm per tick)");
  sub->add_option("--profile", opts->profileFile,
                  "serial hand: bench profile (ports by USB serial, bauds, calibration, IMU bias "
                  "and tilt, geometry); a calibration file is read as a profile too");
  sub->add_option("--spin-deg-s", opts->spinDegPerS,
                  "spin the ball about the vertical, deg/s (the plan without --orbit; default " +
                      model::numberText(device::kDefaultSpinDegPerS) + ")")
      ->check(app::atLeastZero());
  sub->add_option("--orbit", opts->orbitType, "track an orbit: line, ellipse, lissajous or circle")
      ->check(CLI::IsMember({"line", "ellipse", "lissajous", "circle"}));
  sub->add_option("--param", opts->orbitParam,
                  "orbit parameter: line phi (rad), ellipse eta, lissajous kappa")
      ->capture_default_str();
  sub->add_option("--amplitude", opts->amplitudeMm, "orbit amplitude (circle radius), mm")
      ->capture_default_str();
  sub->add_option("--f", opts->fHz, "frequency of the contact point's cycle, Hz")
      ->capture_default_str();
  sub->add_option("--seconds", opts->seconds, "run time, s")->required()->check(app::positive());
  sub->add_flag("--excite", opts->excite,
                "run the excitation plan for identification: a rest for the gyro bias, then a sum "
                "of sinusoids on each finger within the travel and speed limits (for `identify`)");
  sub->add_option("--identified", opts->identifiedFile,
                  "pre-compensate the plan with a model saved by `identify --out FILE`: its k and "
                  "B, its spin efficiency (a larger circle), its servo lag (the input leads) and "
                  "its gyro bias (taken off every reading)");
  sub->add_option("--linear-map", opts->linearMap,
                  "plan with this linear map Xc0 = k B u instead of fitting one: K,B11,B12,B21,B22 "
                  "(B row by row, as `fit --json` prints k and B); `sweep` hands its own fit to "
                  "each run this way")
      ->delimiter(',')
      ->expected(5);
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
      ->check(app::atLeastZero());
  app::addBenchModelOptions(*sub, opts->bench);
  sub->add_option("--seed", opts->seed, "simulated hand: noise seed")->capture_default_str();
  sub->add_flag("--closed-loop", opts->feedback.closedLoop,
                "spin: adapt the circle radius C (then f) each cycle from the IMU's measured spin "
                "until the spin meets --spin-deg-s");
  sub->add_option("--f-max-hz", opts->feedback.fMaxHz,
                  "with --closed-loop: the highest f the loop may raise f to, Hz (slip grows with "
                  "f)")
      ->capture_default_str();
  sub->add_flag("--learn", opts->feedback.learn,
                "orbit: correct the commanded contact path cycle by cycle from the measured "
                "tracking error (iterative learning)");
  sub->add_option("--learn-gain", opts->feedback.learnGain,
                  "with --learn: the learning gain, (0, 1]")
      ->capture_default_str();
  sub->add_option("--learn-limit-mm", opts->feedback.learnLimitMm,
                  "with --learn: the largest correction of the commanded path, mm")
      ->capture_default_str();
  sub->add_option("--learn-from", opts->learnFrom,
                  "with --learn: the contact estimate the learning takes its error from: fused "
                  "(the servos' position and the gyro's fast motion), gyro (dead reckoning, which "
                  "slip shortens) or kinematic (the equilibrium at the measured heights)")
      ->capture_default_str()
      ->check(CLI::IsMember({"fused", "gyro", "kinematic"}));
  sub->add_option("--learn-lag-s", opts->learnLagS,
                  "with --learn: the servo lag the learning filter leads by, s (default: the "
                  "--identified model's, else 0)")
      ->check(CLI::Range(0.0, 1.0));
  sub->add_option("--track-by", opts->trackBy,
                  "the contact estimate the tracking figures use: fused, gyro or kinematic "
                  "(docs/model.md section 5.7)")
      ->capture_default_str()
      ->check(CLI::IsMember({"fused", "gyro", "kinematic"}));
  addParamsOptions(*sub, opts->params);
  sub->callback([opts, &action, sub] {
    // The loops' own options mean nothing without the loop: refuse them rather than ignore them.
    if (!opts->feedback.closedLoop && sub->count("--f-max-hz") > 0) {
      throw CLI::ValidationError("--f-max-hz", "goes with --closed-loop");
    }
    if (!opts->feedback.learn &&
        (sub->count("--learn-gain") > 0 || sub->count("--learn-limit-mm") > 0 ||
         sub->count("--learn-from") > 0 || sub->count("--learn-lag-s") > 0)) {
      throw CLI::ValidationError("--learn-gain/--learn-limit-mm/--learn-from/--learn-lag-s",
                                 "go with --learn");
    }
    opts->geometryGiven = sub->count("--a") + sub->count("--A") + sub->count("--R") > 0;
    action = [opts](Io& io) { return runRun(*opts, io); };
  });
}

}  // namespace ballcloth::cli
