// The operator's main window: the 3-D view and the live plots in the middle, the control panels in
// a dock, the replay timeline in a bottom dock, link health in the status bar. It wires the panels,
// the HandController and the LiveModel together and decides which source the views follow (the
// slider model in manual mode, else the hand or the replay); it computes nothing itself.
#pragma once

#include <QMainWindow>
#include <optional>

#include "app/gui/control_dock.h"
#include "app/gui/gui_options.h"
#include "app/gui/hand_controller.h"
#include "app/gui/live_model.h"
#include "model/linear_map.h"
#include "widgets/panels/connection_panel.h"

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
class TimePlots;
}  // namespace ballcloth::widgets

namespace ballcloth::gui {

class AppSettings;
class MainMenus;
class RunLauncher;
class LinkStatus;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  using Mode = RunMode;

  // settings must outlive the window. Connects the hand the options (or the settings) name.
  MainWindow(const GuiOptions& options, AppSettings& settings, QWidget* parent = nullptr);
  ~MainWindow() override;

  Mode mode() const;
  void setMode(Mode m);
  // Start the selected mode (spin or orbit) as soon as the hand and the fit are ready.
  void requestStart();

  HandController& controller() { return controller_; }
  widgets::ClothView* clothView() const { return view_; }
  widgets::OrbitPlot* orbitPlot() const { return orbitPlot_; }
  widgets::TimePlots* timePlots() const { return timePlots_; }
  widgets::ManualPanel* manualPanel() const { return controlsDock_->manual(); }
  widgets::SpinPanel* spinPanel() const { return controlsDock_->spin(); }
  widgets::OrbitPanel* orbitPanel() const { return controlsDock_->orbit(); }
  widgets::RunControl* runControl() const { return controlsDock_->runControl(); }
  widgets::ParametersPanel* parametersPanel() const { return controlsDock_->parameters(); }
  widgets::ReplayTimeline* timeline() const { return timeline_; }
  ControlDock* controlDock() const { return controlsDock_; }
  LinkStatus* linkStatus() const { return linkStatus_; }
  const std::optional<model::LinearMap>& linearMap() const;

 public slots:
  void openSession(const QString& dir);
  void connectSimulated();

 protected:
  void closeEvent(QCloseEvent* event) override;
  void changeEvent(QEvent* event) override;
  void showEvent(QShowEvent* event) override;

 private:
  void buildPanels();
  void buildMenus();
  void wireHand();
  void wireReplay();
  void connectChoice(const widgets::ConnectionChoice& choice);
  device::HandOptions handOptions(const widgets::ConnectionChoice& choice) const;
  void onRows(const std::vector<device::SessionRow>& rows, bool hasReference);
  bool viewFollowsSlider() const;
  void showPlannedReference();
  void updateRunControl();
  void onParamsChanged(const model::Params& p);
  void fitToScreen();
  void saveLayout();
  void retranslate();

  GuiOptions options_;
  AppSettings& settings_;
  HandController controller_;
  LiveModel live_;

  widgets::ClothView* view_ = nullptr;
  widgets::OrbitPlot* orbitPlot_ = nullptr;
  widgets::TimePlots* timePlots_ = nullptr;
  widgets::ReplayTimeline* timeline_ = nullptr;
  ControlDock* controlsDock_ = nullptr;
  QDockWidget* timelineDock_ = nullptr;
  LinkStatus* linkStatus_ = nullptr;
  QLabel* message_ = nullptr;

  MainMenus* menus_ = nullptr;

  RunLauncher* launcher_ = nullptr;
  bool fittedOnShow_ = false;
  QString lastHandMessage_;
};

}  // namespace ballcloth::gui
