#include "app/gui/run_launcher.h"

#include <utility>

#include "app/gui/app_settings.h"
#include "app/gui/hand_controller.h"
#include "widgets/panels/orbit_panel.h"
#include "widgets/panels/parameters_panel.h"
#include "widgets/panels/spin_panel.h"

namespace ballcloth::gui {
namespace {

// Interactive runs go on until Stop; the run controller needs an end, so give it an hour.
constexpr double kInteractiveRunS = 3600.0;

}  // namespace

RunLauncher::RunLauncher(HandController& controller, AppSettings& settings, Panels panels,
                         QString recordDir, QObject* parent)
    : QObject(parent),
      controller_(controller),
      settings_(settings),
      panels_(panels),
      recordDir_(std::move(recordDir)) {
  // A run the device thread could not start (a spin beyond the travel, a bad plan) says so here
  // too, as one that could not even be asked for does.
  connect(&controller_, &HandController::startFailed, this, &RunLauncher::startFailed);
}

void RunLauncher::request(RunMode mode, bool demo) {
  if (mode == RunMode::kManual) {
    return;
  }
  pending_ = Request{mode, demo};
  tryStart();
}

void RunLauncher::setLinearMap(const std::optional<model::LinearMap>& map) {
  map_ = map;
  tryStart();
}

void RunLauncher::setIdentifiedModel(const std::optional<device::IdentifiedModel>& model) {
  identified_ = model;
  panels_.spin->setIdentifiedModel(model);
}

void RunLauncher::tryStart() {
  if (!pending_ || !controller_.isConnected() || !map_ || (controller_.playback() != nullptr)) {
    return;
  }
  const Request request = *pending_;
  pending_.reset();
  device::RunOptions run;
  run.params = panels_.parameters->params();
  run.map = map_;
  run.identified = identified_;
  run.durationS = kInteractiveRunS;
  run.recordParent = (recordDir_.isEmpty() ? settings_.recordDir() : recordDir_).toStdString();
  run.hand = device::handRecord(controller_.handOptions(), controller_.hand()->describe());
  runningSpin_ = request.mode == RunMode::kSpin;
  if (runningSpin_) {
    widgets::SpinPanel& spin = *panels_.spin;
    if (request.demo && !spin.plan().fits && spin.plan().fMinHz > 0.0) {
      // A demo should run, not stop at the travel check: take the lowest f that fits.
      spin.useLowestFittingF();
    }
    run.plan = spin.runPlan();
    run.feedback.closedLoop = spin.closedLoop();
    settings_.setSpin(run.plan.spinDegPerS, run.plan.fHz);
  } else {
    run.plan.kind = device::PlanKind::kOrbit;
    run.plan.orbit = panels_.orbit->orbit();
    run.plan.fHz = run.plan.orbit.fHz;
    settings_.setOrbit(run.plan.orbit);
    run.feedback.learn = panels_.orbit->learn();
  }
  run.feedback.maxSpeedMmPerS = controller_.handOptions().safety.maxSpeedMmPerS;
  const QString error = controller_.startRun(run);
  if (!error.isEmpty()) {
    emit startFailed(error);
  }
}

}  // namespace ballcloth::gui
