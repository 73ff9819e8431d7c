// The main window's menu bar: File, Hand, Bench, View and Help with their actions, shortcuts and texts.
// It holds no behaviour: the window connects each action's triggered() to what it does.
#pragma once

#include <QObject>
#include <array>

class QAction;
class QMenu;
class QMenuBar;

namespace ballcloth::gui {

class MainMenus : public QObject {
  Q_OBJECT

 public:
  struct Actions {
    QAction* open = nullptr;
    QAction* identify = nullptr;       // "Identify from session…"
    QAction* saveIdentified = nullptr;  // enabled while there is an identified model
    QAction* exportCsv = nullptr;
    QAction* screenshot = nullptr;
    QAction* quit = nullptr;
    QAction* connectSim = nullptr;
    QAction* disconnect = nullptr;
    QAction* start = nullptr;
    QAction* stop = nullptr;
    QAction* estop = nullptr;  // shows Esc, which the run control's own shortcut handles
    QAction* useIdentified = nullptr;  // checkable: runs plan with the identified model
    QAction* benchSetup = nullptr;   // the Bench set-up flow from its first page
    QAction* benchPorts = nullptr;   // ... at its Ports page
    QAction* benchServos = nullptr;  // ... at its Servos page
    QAction* benchZero = nullptr;    // ... at its Fingertip zero and direction page
    QAction* benchImu = nullptr;     // ... at its IMU page
    QAction* benchSaveProfile = nullptr;  // ... at its Save profile page
    QAction* benchOpenProfile = nullptr;  // open a bench profile file and use it
    QAction* resetView = nullptr;
    QAction* viewFront = nullptr;
    QAction* viewTop = nullptr;
    QAction* viewSide = nullptr;
    QAction* pausePlots = nullptr;
    QAction* playPause = nullptr;
    QAction* about = nullptr;
  };

  // Adds the menus to bar; the actions belong to the menus, so to the bar's window.
  explicit MainMenus(QMenuBar* bar, QObject* parent = nullptr);

  const Actions& actions() const { return actions_; }
  // Sets every title and text in the current language.
  void retranslate();

 private:
  std::array<QMenu*, 5> menus_{};  // File, Hand, Bench, View, Help
  Actions actions_;
};

}  // namespace ballcloth::gui
