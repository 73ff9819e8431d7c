// The Ports page of the Bench set-up flow: the servo bus port and the IMU port, chosen from the
// serial ports the system lists (with their USB serial numbers, so a saved profile finds the
// adapters again after a replug) or typed (a ballcloth-sim pty link). The list is read in the
// background.
#pragma once

#include <QWizardPage>
#include <vector>

#include "device/transport/port_list.h"
#include "widgets/setup/bench_setup_context.h"

class QComboBox;
class QLabel;
class QPushButton;

namespace ballcloth::widgets {

class BackgroundTasks;

class PortsPage : public QWizardPage {
  Q_OBJECT

 public:
  explicit PortsPage(BenchSetupContext& context, QWidget* parent = nullptr);

  void initializePage() override;
  bool validatePage() override;

  // Lists the ports again, in the background.
  void refresh();
  // The port list arrived (public so a test can give it ports this machine does not have).
  void showPorts(const std::vector<device::PortInfo>& ports);

  QComboBox* servoPortBox() const { return servoPort_; }
  QComboBox* imuPortBox() const { return imuPort_; }
  QLabel* messageLabel() const { return message_; }
  // Disabled while the list is being read.
  QPushButton* refreshButton() const { return refresh_; }

 private:
  // The serial number the list gives the path in box, or empty.
  QString serialFor(const QComboBox* box) const;

  BenchSetupContext& context_;
  QComboBox* servoPort_ = nullptr;
  QComboBox* imuPort_ = nullptr;
  QLabel* servoSerial_ = nullptr;
  QLabel* imuSerial_ = nullptr;
  QLabel* message_ = nullptr;
  QPushButton* refresh_ = nullptr;
  BackgroundTasks* tasks_ = nullptr;
  std::vector<device::PortInfo> ports_;
};

}  // namespace ballcloth::widgets
