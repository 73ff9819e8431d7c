// The control dock: the run control (emergency stop, Start/Stop, torque) pinned at the top, and
// under it five tabs: the three modes (Manual, Spin, Orbit), Setup (connection, parameters and the
// physics fit) and Experiments (the spin-rate sweep). Each tab scrolls vertically on its own, so
// the dock fits a 640 px high screen while the emergency stop and Start/Stop never scroll away; the
// tab bar never scrolls either (the dock is as wide as its tabs and pages need). The mode is that
// of the last mode tab chosen: looking at Setup or Experiments keeps it.
#pragma once

#include <QDockWidget>
#include <memory>

class QGroupBox;
class QLabel;
class QTabWidget;

namespace ballcloth::widgets {
class ConnectionPanel;
class ManualPanel;
class OrbitPanel;
class ParametersPanel;
class PhysicsFitBox;
class RunControl;
class SpinPanel;
class SweepPanel;
}  // namespace ballcloth::widgets

namespace ballcloth::gui {

enum class RunMode { kManual, kSpin, kOrbit };

class ControlDock : public QDockWidget {
  Q_OBJECT

 public:
  // Tab order; the mode tabs come first, in RunMode order.
  enum class Page { kManual, kSpin, kOrbit, kSetup, kExperiments };

  explicit ControlDock(QWidget* parent = nullptr);

  RunMode mode() const { return mode_; }
  // Selects the mode's tab.
  void setMode(RunMode m);
  void showPage(Page page);

  QTabWidget* tabs() const { return tabs_; }
  widgets::RunControl* runControl() const { return runControl_; }
  widgets::ManualPanel* manual() const { return manual_; }
  widgets::SpinPanel* spin() const { return spin_; }
  widgets::OrbitPanel* orbit() const { return orbit_; }
  widgets::ConnectionPanel* connection() const { return connection_; }
  widgets::ParametersPanel* parameters() const { return parameters_; }
  // Under the parameters: the physics bench's own k and B, offered while a physics bench runs.
  widgets::PhysicsFitBox* physicsFit() const { return physicsFit_; }
  // The figures of the run that ended last, or of the session being replayed (RunSummaryText);
  // hidden while empty.
  void showRunSummary(const QString& text);
  widgets::SweepPanel* sweep() const { return sweep_; }

 signals:
  void modeChanged(RunMode m);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslate();
  void fitWidthToContents();

  widgets::RunControl* runControl_ = nullptr;
  widgets::ManualPanel* manual_ = nullptr;
  widgets::SpinPanel* spin_ = nullptr;
  widgets::OrbitPanel* orbit_ = nullptr;
  widgets::ConnectionPanel* connection_ = nullptr;
  widgets::ParametersPanel* parameters_ = nullptr;
  widgets::PhysicsFitBox* physicsFit_ = nullptr;
  widgets::SweepPanel* sweep_ = nullptr;
  QGroupBox* connectionBox_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  QLabel* runSummary_ = nullptr;
  RunMode mode_ = RunMode::kManual;
  // The dock's content (run control and tabs). Owned here rather than left to QWidget's deletion
  // of children, and declared last, so it dies first, while this is still a whole ControlDock: a
  // dying QTabWidget still emits currentChanged, and the handler above must find mode_ alive.
  std::unique_ptr<QWidget> controls_;
};

}  // namespace ballcloth::gui
