// The bench set-up page "Fingertip zero and direction" (docs/hardware.md section 5.1): jog each
// fingertip in 0.1 mm and 1 mm steps (the buttons repeat while held; Up/Down jog finger 1 and
// PageUp/PageDown finger 2, Shift for 1 mm) until the cloth is level, "Set zero here" records both
// present ticks as the zero, "Check direction" moves each fingertip up 2 mm and back and asks
// whether it rose (the sign), and the pinion radius gives the mm per tick. Every bus step runs in
// the background (ServoSession); steps asked for while one runs are added up and sent next, so a
// held key never queues a backlog. Results go into the shared BenchSetupContext. The servo bus
// stays open, with the torque on, from the first step until releasePort() (the wizard calls it
// when the page is left or closed): then the torque goes off and the port is free for the hand.
#pragma once

#include <QWizardPage>
#include <array>
#include <memory>

#include "device/transport/transport.h"
#include "widgets/common/background_tasks.h"
#include "widgets/setup/bench_setup_context.h"

class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace ballcloth::widgets {

class ServoSession;

class FingertipZeroPage : public QWizardPage {
  Q_OBJECT

 public:
  // context must outlive the page.
  explicit FingertipZeroPage(BenchSetupContext& context, QWidget* parent = nullptr);
  ~FingertipZeroPage() override;

  // For tests: the text shown for finger (0, 1), the status line, and whether a step is running.
  QString fingerText(int finger) const;
  QString statusText() const;
  bool busy() const { return busy_; }
  QPushButton* jogButton(int finger, double mm) const;
  QPushButton* zeroButton() const { return zeroButton_; }
  QPushButton* checkButton() const { return checkButton_; }
  QPushButton* answerButton(int finger, bool rose) const;
  QDoubleSpinBox* pinionRadius() const { return pinionRadius_; }

  // The servo bus is open (or a step or the release is running).
  bool holdsPort() const { return busy_ || releasing_ || portOpen_; }
  // Turns the torque off and closes the servo bus, after a step under way; jogs still waiting are
  // dropped. portReleased() follows (at once when the port was not open).
  void releasePort();

 signals:
  void stepFinished();
  void portReleased();

 protected:
  void keyPressEvent(QKeyEvent* event) override;

 private:
  template <class Step, class Failure, class Shown>
  void runStep(Step step, Failure failure, Shown shown);
  void jog(int finger, double mm);
  void pump();
  void setZero();
  void checkDirection();
  void answer(int finger, bool rose);
  void setStatus(const QString& text, bool failure);
  // The servo bus did not open (or no port is chosen): says so for every step alike.
  void showPortFailure(const device::TransportStatus& failure);
  void showFinger(int finger, int ticks);

  BenchSetupContext& context_;
  std::shared_ptr<ServoSession> session_;
  BackgroundTasks tasks_;
  std::array<double, 2> pendingMm_{0.0, 0.0};
  bool busy_ = false;
  bool portOpen_ = false;       // the session holds the bus after the last step
  bool releaseWanted_ = false;  // releasePort() asked while a step ran
  bool releasing_ = false;
  std::array<QLabel*, 2> fingerLabels_{};
  std::array<std::array<QPushButton*, 4>, 2> jogButtons_{};
  std::array<std::array<QPushButton*, 2>, 2> answerButtons_{};
  QPushButton* zeroButton_ = nullptr;
  QPushButton* checkButton_ = nullptr;
  QDoubleSpinBox* pinionRadius_ = nullptr;
  QLabel* status_ = nullptr;
};

}  // namespace ballcloth::widgets
