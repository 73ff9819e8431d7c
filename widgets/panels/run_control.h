// Run control: Start and Stop of the selected mode, the emergency stop and the torque state. The
// emergency stop is always enabled and bound to Esc for the whole application (the shortcut works
// whichever window or dock has focus); it only emits a request: the owner of the hand acts on it.
// A request the hand has not yet confirmed shows as under way (the emergency stop until the
// servos report the torque off, a torque change, a run that is stopping), so the operator sees
// that it was taken even while the hand is still at it.
#pragma once

#include <QWidget>
#include <optional>

class QLabel;
class QPushButton;
class QShortcut;

namespace ballcloth::widgets {

class RunControl : public QWidget {
  Q_OBJECT

 public:
  explicit RunControl(QWidget* parent = nullptr);

  // What the hand reports and what is under way; drives the labels and which buttons are enabled.
  struct State {
    bool connected = false;  // a live hand that can be driven
    // The hand plays a recording (connected is false then: nothing can be driven); the torque
    // label says so instead of "Not connected".
    bool replay = false;
    bool running = false;      // a run asked for, going or stopping
    bool runStopping = false;  // Stop asked for; the run's session is being closed
    bool torqueOn = false;
    bool emergencyStopped = false;
    bool stopPending = false;             // the emergency stop is on its way to the servos
    std::optional<bool> torqueRequested;  // torque on (true) or off asked for, not yet done
    bool operator==(const State&) const = default;
  };
  void setState(const State& state);
  const State& state() const { return state_; }
  // The torque line under the buttons (for tests).
  QString torqueText() const;

  QPushButton* startButton() const { return start_; }
  QPushButton* stopButton() const { return stop_; }
  QPushButton* emergencyStopButton() const { return estop_; }

 signals:
  void startRequested();
  void stopRequested();
  void emergencyStopRequested();
  void clearEmergencyStopRequested();
  void torqueRequested(bool on);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslate();

  QPushButton* start_ = nullptr;
  QPushButton* stop_ = nullptr;
  QPushButton* estop_ = nullptr;
  QPushButton* clear_ = nullptr;
  QPushButton* torque_ = nullptr;
  QLabel* torqueLabel_ = nullptr;
  QShortcut* escape_ = nullptr;
  State state_;
  bool initialized_ = false;
};

}  // namespace ballcloth::widgets
