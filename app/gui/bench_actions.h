// What --bench does before it quits: the operator's actions, each through the window's own
// controls and each waited for until the hand has answered, so that the UI-thread figures cover
// them all: stop the run, start it again, the emergency stop (an Esc key press through the event
// queue, as a keyboard's), its reset, torque on, disconnect, connect again. The stall meter is told
// which action is under way; the e-stop prints the wall-clock time of its key press, for matching
// against the torque-off packet on the wire (strace -tt of the program).
#pragma once

#include <QObject>
#include <QString>
#include <functional>
#include <vector>

namespace ballcloth::gui {

class MainWindow;
class UiStallMeter;

class BenchActions : public QObject {
  Q_OBJECT

 public:
  // window and meter must outlive this.
  BenchActions(MainWindow& window, UiStallMeter& meter, QObject* parent = nullptr);

  // Goes through the actions; finished() follows (also when one timed out, which it says).
  void start();

 signals:
  void finished();

 private:
  struct Action {
    QString name;
    std::function<void()> act;
    std::function<bool()> done;
  };
  void next();

  MainWindow& window_;
  UiStallMeter& meter_;
  std::vector<Action> actions_;
  std::size_t at_ = 0;
};

}  // namespace ballcloth::gui
