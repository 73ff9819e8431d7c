// The hand's events as the main window shows them: what HandController reports (connected,
// disconnected, status, runs starting and ending, requests under way) goes to the Connection panel,
// the run control and the menus' Start and Stop, the status bar's message and link health, the
// replay dock and the Spin panel's feedback figures; the run control's requests go back to the
// controller. It owns nothing and computes nothing: the window's parts outlive it.
#pragma once

#include <QObject>
#include <QString>

#include "app/gui/main_menus.h"

class QDockWidget;
class QLabel;

namespace ballcloth::widgets {
class ReplayTimeline;
}

namespace ballcloth::gui {

class ControlDock;
class HandController;
class LinkStatus;
class RunLauncher;

class HandBinding : public QObject {
  Q_OBJECT

 public:
  struct Parts {
    ControlDock* dock = nullptr;
    LinkStatus* link = nullptr;
    QLabel* message = nullptr;  // the status bar's message
    QDockWidget* timelineDock = nullptr;
    widgets::ReplayTimeline* timeline = nullptr;
    const MainMenus::Actions* actions = nullptr;
  };

  HandBinding(HandController& controller, RunLauncher& launcher, Parts parts,
              QObject* parent = nullptr);

  // Start the selected mode (spin or orbit) as soon as the hand and the fit are ready.
  void requestStart();

 private:
  void onConnected(const QString& description);
  void onStatus();
  void updateRunControl();

  HandController& controller_;
  RunLauncher& launcher_;
  Parts parts_;
  QString lastHandMessage_;
};

}  // namespace ballcloth::gui
