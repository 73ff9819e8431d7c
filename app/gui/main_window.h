// The operator's main window: the 3-D view and the live plots in the middle, the control panels in
// a dock, the replay timeline in a bottom dock, link health in the status bar. It creates the
// HandController, the FitService, the CalibrationStore, the RunLauncher, the ViewRouter (which
// decides what the views show), the HandBinding (the hand's events to the panels), the
// ProfileController (the bench profile in use) and the IdentificationBinding, connects them to the
// panels and carries out the start-up choice (startup_choice.h); it computes nothing itself.
//
// Closing waits for the hand: the first close asks the device thread to end a run and disconnect,
// keeps the window (and its emergency stop) up meanwhile, and closes once the hand is gone;
// closed() then says so.
//
// Lifetimes: the widgets are children of the window, deleted by QWidget after every member. The
// members that route signals die before them (the last declared first), and every handler on a
// widget's signal that touches a member has that member (or wiring_, declared last) as its context,
// so a widget that signals while it dies (a QTabWidget does) reaches no destroyed member.
#pragma once

#include <QMainWindow>
#include <memory>
#include <optional>

#include "app/gui/calibration_store.h"
#include "app/gui/control_dock.h"
#include "app/gui/fit_service.h"
#include "app/gui/gui_options.h"
#include "app/gui/hand_controller.h"
#include "app/gui/physics_fit_service.h"
#include "app/gui/profile_controller.h"
#include "app/gui/sweep_service.h"
#include "model/linear_map.h"
#include "widgets/panels/connection_panel.h"
#include "widgets/setup/bench_setup_context.h"

class QAction;
class QDockWidget;
class QLabel;

namespace ballcloth::widgets {
class ClothView;
class ConnectionPanel;
class ManualPanel;
class OrbitPanel;
class OrbitPlot;
class ParametersPanel;
class ReplayTimeline;
class RunControl;
class SpinPanel;
class BenchSetupWizard;
class TimePlots;
}  // namespace ballcloth::widgets

namespace ballcloth::gui {

class AppSettings;
class HandBinding;
class IdentificationBinding;
class MainMenus;
class RunLauncher;
class LinkStatus;
class TimelineBinding;
class ViewRouter;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  using Mode = RunMode;

  // settings must outlive the window. Connects the hand the options (or the settings) name.
  MainWindow(const GuiOptions& options, AppSettings& settings, QWidget* parent = nullptr);
  ~MainWindow() override;  // deletes the Bench set-up flow before what it reads

  Mode mode() const;
  void setMode(Mode m);
  // Start the selected mode (spin or orbit) as soon as the hand and the fit are ready.
  void requestStart();

  HandController& controller() { return controller_; }
  FitService& fitService() { return fitService_; }
  PhysicsFitService& physicsFitService() { return physicsFitService_; }
  SweepService& sweepService() { return sweepService_; }
  widgets::ClothView* clothView() const { return view_; }
  widgets::OrbitPlot* orbitPlot() const { return orbitPlot_; }
  widgets::TimePlots* timePlots() const { return timePlots_; }
  widgets::ManualPanel* manualPanel() const { return controlsDock_->manual(); }
  widgets::SpinPanel* spinPanel() const { return controlsDock_->spin(); }
  widgets::OrbitPanel* orbitPanel() const { return controlsDock_->orbit(); }
  widgets::RunControl* runControl() const { return controlsDock_->runControl(); }
  widgets::ParametersPanel* parametersPanel() const { return controlsDock_->parameters(); }
  widgets::PhysicsFitBox* physicsFitBox() const { return controlsDock_->physicsFit(); }
  widgets::ConnectionPanel* connectionPanel() const { return controlsDock_->connection(); }
  // The status bar's message.
  QString statusMessage() const;
  widgets::ReplayTimeline* timeline() const { return timeline_; }
  ControlDock* controlDock() const { return controlsDock_; }
  LinkStatus* linkStatus() const { return linkStatus_; }
  IdentificationBinding& identification() { return *identification_; }
  RunLauncher& launcher() { return *launcher_; }
  const MainMenus& menus() const { return *menus_; }
  const std::optional<model::LinearMap>& linearMap() const;
  // The bench profile in use (empty: none), and what the serial hand takes from it.
  const QString& profilePath() const { return profiles_->path(); }
  const device::ImuCorrection& imuCorrection() const { return profiles_->imuCorrection(); }
  const widgets::BenchSetupContext& benchContext() const { return profiles_->benchContext(); }
  ProfileController& profiles() { return *profiles_; }
  // The Bench set-up flow, once opened (null before).
  widgets::BenchSetupWizard* benchSetup() const { return benchWizard_; }
  // Opens the Bench set-up flow (non-modal, made on first use) at the page with id.
  void openBenchSetup(int pageId);

 signals:
  // The window has closed, after its hand was disconnected.
  void closed();

 public slots:
  void openSession(const QString& dir);
  void connectSimulated();

 protected:
  void closeEvent(QCloseEvent* event) override;
  void changeEvent(QEvent* event) override;
  void showEvent(QShowEvent* event) override;

 private:
  void buildPanels();
  void wirePanels();
  void buildMenus();
  // Carries out the start-up choice: the profile to open, the hand to connect or the replay.
  void start();
  // Connects choice; a bench hand waits until the Bench set-up pages have freed the ports.
  void connectChoice(const widgets::ConnectionChoice& choice);
  void onProfileDone(const widgets::ConnectionChoice& choice, ProfileController::Then then,
                     bool opened);
  device::HandOptions handOptions(const widgets::ConnectionChoice& choice) const;
  void onParamsChanged(const model::Params& p);
  void onFitted(const model::LinearFit& fit, const model::Params& p);
  void fitToScreen();
  void saveLayout();
  void retranslate();

  GuiOptions options_;
  AppSettings& settings_;
  // Outlive the objects below, which talk to them.
  HandController controller_;
  FitService fitService_;
  PhysicsFitService physicsFitService_;
  CalibrationStore calibrationStore_;
  SweepService sweepService_;

  widgets::ClothView* view_ = nullptr;
  widgets::OrbitPlot* orbitPlot_ = nullptr;
  widgets::TimePlots* timePlots_ = nullptr;
  widgets::ReplayTimeline* timeline_ = nullptr;
  ControlDock* controlsDock_ = nullptr;
  QDockWidget* timelineDock_ = nullptr;
  LinkStatus* linkStatus_ = nullptr;
  QLabel* message_ = nullptr;
  QLabel* planningModel_ = nullptr;  // which model the next runs plan with

  MainMenus* menus_ = nullptr;
  widgets::BenchSetupWizard* benchWizard_ = nullptr;
  // A bench hand to connect once the Bench set-up pages have freed the ports.
  std::optional<widgets::ConnectionChoice> connectAfterSetup_;
  // The bench of the simulated hand connected last, when it is a physics bench: the physics fit
  // settles its geometry and settings.
  std::optional<device::BenchModel> physicsBench_;

  bool fittedOnShow_ = false;
  bool closing_ = false;  // a close was asked for; the window goes once the hand has

  // The bench profile in use, with what the set-up pages share (the wizard reads it, and the
  // destructor deletes the wizard first).
  std::unique_ptr<ProfileController> profiles_;
  std::unique_ptr<RunLauncher> launcher_;
  std::unique_ptr<ViewRouter> router_;
  std::unique_ptr<TimelineBinding> timelineBinding_;
  std::unique_ptr<HandBinding> hand_;
  std::unique_ptr<IdentificationBinding> identification_;
  // Context of the window's own handlers on widget signals: declared last, it dies first of the
  // members and so cuts those connections before anything they touch is gone.
  QObject wiring_;
};

}  // namespace ballcloth::gui
