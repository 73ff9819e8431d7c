// Starts the spin and orbit runs the operator (or --demo) asks for. A request waits until a hand
// is connected (not a replay) and the linear fit is ready; the run then takes its plan from the
// Spin panel (rate, f, linear or exact inverse) or the Orbit panel, the geometry and calibration
// from the Parameters panel, records under the recording folder and is remembered in the
// settings; with an identified model in use the plan is pre-compensated with it, as `ballcloth-cli
// run --identified` does. A --demo spin whose P exceeds the travel takes the lowest f that fits rather than
// stopping at the check.
#pragma once

#include <QObject>
#include <QString>
#include <optional>

#include "app/gui/control_dock.h"
#include "device/run/identified_model.h"
#include "model/linear_map.h"

namespace ballcloth::widgets {
class OrbitPanel;
class ParametersPanel;
class SpinPanel;
}  // namespace ballcloth::widgets

namespace ballcloth::gui {

class AppSettings;
class HandController;

class RunLauncher : public QObject {
  Q_OBJECT

 public:
  struct Panels {
    widgets::SpinPanel* spin = nullptr;
    const widgets::OrbitPanel* orbit = nullptr;
    const widgets::ParametersPanel* parameters = nullptr;
  };

  // recordDir: where runs are recorded; empty: the settings' recording folder at start time.
  // controller, settings and the panels must outlive the launcher.
  RunLauncher(HandController& controller, AppSettings& settings, Panels panels, QString recordDir,
              QObject* parent = nullptr);

  // Asks for a run of mode (spin or orbit; manual runs nothing), started at once when it can be.
  void request(RunMode mode, bool demo = false);
  bool pending() const { return pending_.has_value(); }
  // Starts the waiting request if the hand and the map are ready; call when a hand connects.
  void tryStart();

  // The map runs use; empty while the fit for the current geometry is still running.
  void setLinearMap(const std::optional<model::LinearMap>& map);
  const std::optional<model::LinearMap>& linearMap() const { return map_; }

  // The identified model the next runs plan with (device/run/run_plan.h); empty: the nominal model.
  // The Spin panel plans with the same model, so that its figures are those of the next run.
  void setIdentifiedModel(const std::optional<device::IdentifiedModel>& model);
  const std::optional<device::IdentifiedModel>& identifiedModel() const { return identified_; }

  // Whether the run started last is a spin run (else an orbit run).
  bool runningSpin() const { return runningSpin_; }

 signals:
  // The run could not start: refused at once, or by the device thread
  // (HandController::startFailed).
  void startFailed(const QString& error);

 private:
  struct Request {
    RunMode mode = RunMode::kSpin;
    bool demo = false;
  };

  HandController& controller_;
  AppSettings& settings_;
  Panels panels_;
  QString recordDir_;
  std::optional<model::LinearMap> map_;
  std::optional<device::IdentifiedModel> identified_;
  std::optional<Request> pending_;
  bool runningSpin_ = false;
};

}  // namespace ballcloth::gui
