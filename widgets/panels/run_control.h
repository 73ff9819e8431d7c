// Run control: Start and Stop of the selected mode, the emergency stop and the torque state. The
// emergency stop is always enabled and bound to Esc for the whole application (the shortcut works
// whichever window or dock has focus); it only emits a request: the owner of the hand acts on it.
#pragma once

#include <QWidget>

class QLabel;
class QPushButton;
class QShortcut;

namespace ballcloth::widgets {

class RunControl : public QWidget {
  Q_OBJECT

 public:
  explicit RunControl(QWidget* parent = nullptr);

  // What the hand reports; drives the labels and which buttons are enabled.
  // replay: the hand plays a recording (connected is false then: nothing can be driven); the
  // torque label says so instead of "Not connected".
  void setState(bool connected, bool running, bool torqueOn, bool emergencyStopped,
                bool replay = false);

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
  bool connected_ = false;
  bool running_ = false;
  bool torqueOn_ = false;
  bool stopped_ = false;
  bool replay_ = false;
  bool initialized_ = false;
};

}  // namespace ballcloth::widgets
