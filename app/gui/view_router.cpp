#include "app/gui/view_router.h"

#include "app/gui/control_dock.h"
#include "app/gui/hand_controller.h"
#include "app/gui/planned_reference.h"
#include "app/gui/run_launcher.h"
#include "widgets/panels/manual_panel.h"
#include "widgets/panels/orbit_panel.h"
#include "widgets/panels/spin_panel.h"
#include "widgets/plots/orbit_plot.h"
#include "widgets/plots/time_plots.h"
#include "widgets/view3d/cloth_view.h"

namespace ballcloth::gui {

ViewRouter::ViewRouter(HandController& controller, const ControlDock& dock,
                       const RunLauncher& launcher, Views views, const model::Params& params,
                       QObject* parent)
    : QObject(parent),
      controller_(controller),
      dock_(dock),
      launcher_(launcher),
      views_(views),
      live_(params) {
  connect(&controller_, &HandController::connected, this, &ViewRouter::resetViews);
  connect(&controller_, &HandController::replayRestarted, this, &ViewRouter::resetViews);
  connect(&controller_, &HandController::runStarted, this, &ViewRouter::onRunStarted);
  connect(&controller_, &HandController::runEnded, this,
          [this] { live_.setSpinTarget(std::nullopt); });
  connect(&controller_, &HandController::rowsArrived, this, &ViewRouter::onRows);

  connect(&dock_, &ControlDock::modeChanged, this, [this] {
    showPlannedReference();
    followSlider();
  });
  connect(dock_.manual(), &widgets::ManualPanel::equilibriumChanged, this,
          [this](const model::Equilibrium& eq) {
            if (followsSlider()) views_.view->setEquilibrium(eq);
          });
  connect(dock_.spin(), &widgets::SpinPanel::planChanged, this, &ViewRouter::showPlannedReference);
  connect(dock_.orbit(), &widgets::OrbitPanel::orbitChanged, this,
          &ViewRouter::showPlannedReference);
}

void ViewRouter::setParams(const model::Params& p) {
  live_.setParams(p);
  views_.view->setBallRadius(p.R);
}

double ViewRouter::shownTimeS() const { return live_.hasSample() ? live_.lastSample().tS : 0.0; }

bool ViewRouter::followsSlider() const {
  return dock_.mode() == RunMode::kManual && !controller_.isRunning() && !controller_.playback();
}

void ViewRouter::resetViews() {
  live_.reset();
  views_.orbitPlot->clear();
  views_.timePlots->clear();
}

void ViewRouter::onRunStarted() {
  resetViews();
  if (launcher_.runningSpin()) {
    // The target, not the rate an identified model plans the circle for.
    const device::RunPlan plan = dock_.spin()->runPlan();
    live_.setSpinTarget(plan.spinDegPerS);
    live_.setSpinWindowSeconds(1.0 / plan.fHz);
  } else {
    live_.setSpinTarget(std::nullopt);
  }
}

void ViewRouter::onRows(const std::vector<device::SessionRow>& rows, bool hasReference) {
  const std::vector<widgets::PlotSample> samples = live_.add(rows, hasReference);
  views_.orbitPlot->appendSamples(samples);
  views_.timePlots->appendSamples(samples);
  if (followsSlider()) return;
  // A plant that simulates its cloth (the physics bench) is drawn as it is, ball at its true pose;
  // otherwise the model's cloth at the measured heights with the estimate's orientation.
  const device::SessionRow* last = rows.empty() ? nullptr : &rows.back();
  if (last && last->truth && last->truth->cloth && last->truth->hasPose) {
    views_.view->setSimulatedCloth(*last->truth->cloth, *last->truth);
  } else {
    views_.view->setEquilibrium(live_.equilibrium());
    views_.view->setBallOrientation(live_.orientation());
  }
  if (hasReference) views_.view->setReferenceOrbit(live_.referenceTail());
  views_.view->setMeasuredOrbit(live_.measuredTail());
}

void ViewRouter::followSlider() {
  if (followsSlider()) views_.view->setEquilibrium(dock_.manual()->equilibrium());
}

void ViewRouter::showPlannedReference() {
  if (controller_.isRunning() || controller_.playback()) return;  // the live tail is shown then
  const RunMode mode = dock_.mode();
  if (mode == RunMode::kSpin && dock_.spin()->plan().ok) {
    views_.view->setReferenceOrbit(
        plannedReference(dock_.spin()->plan().orbit(), kPlannedReferencePoints));
  } else if (mode == RunMode::kOrbit) {
    views_.view->setReferenceOrbit(
        plannedReference(dock_.orbit()->orbit(), kPlannedReferencePoints));
  } else {
    views_.view->setReferenceOrbit({});
  }
}

}  // namespace ballcloth::gui
