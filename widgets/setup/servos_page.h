// The Servos page of the Bench set-up flow: scans the servo bus chosen on the Ports page (one
// broadcast PING per baud, in the background), lists the servos found with model, firmware and
// baud, reports two servos on one ID, and gives the selected servo a new ID, baud or position
// limits, or switches its torque off (EEPROM settings need it off). Every bus job runs in the
// background, one at a time; the page can go on once the servos ballcloth expects (the fingertip
// calibration's IDs) answer at one baud, which it writes into the context.
#pragma once

#include <QWizardPage>

#include "device/dynamixel/bus_scan.h"
#include "device/dynamixel/servo_setup.h"
#include "widgets/setup/bench_setup_context.h"

class QComboBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace ballcloth::widgets {

class BackgroundTasks;

class ServosPage : public QWizardPage {
  Q_OBJECT

 public:
  explicit ServosPage(BenchSetupContext& context, QWidget* parent = nullptr);

  void initializePage() override;
  bool isComplete() const override;
  bool validatePage() override;

  // Starts a scan of context.servoPort in the background.
  void scan();
  bool busy() const { return busy_; }
  const device::dxl::ScanResult& lastScan() const { return scan_; }

  QTableWidget* servoTable() const { return table_; }
  QLabel* messageLabel() const { return message_; }
  QLabel* collisionLabel() const { return collisions_; }
  QSpinBox* maxIdBox() const { return maxId_; }
  QSpinBox* newIdBox() const { return newId_; }
  QComboBox* newBaudBox() const { return newBaud_; }
  QSpinBox* minLimitBox() const { return minLimit_; }
  QSpinBox* maxLimitBox() const { return maxLimit_; }
  QPushButton* scanButton() const { return scanButton_; }
  QPushButton* setIdButton() const { return setId_; }
  QPushButton* setBaudButton() const { return setBaud_; }
  QPushButton* setLimitsButton() const { return setLimits_; }
  QPushButton* torqueOffButton() const { return torqueOff_; }

 signals:
  // A scan or a change has finished and the page shows its result.
  void jobFinished();

 private:
  enum class Change { kId, kBaud, kLimits, kTorqueOff };
  void showScan(const device::dxl::ScanResult& result);
  void change(Change what);
  void showChange(Change what, int row, const device::dxl::SetupResult& result, int value);
  void setBusy(bool busy);
  QString describe(const device::dxl::SetupResult& result) const;
  // The baud at which every expected finger servo answered, or 0.
  int fingerBaud() const;

  BenchSetupContext& context_;
  QTableWidget* table_ = nullptr;
  QLabel* message_ = nullptr;
  QLabel* collisions_ = nullptr;
  QSpinBox* maxId_ = nullptr;
  QSpinBox* newId_ = nullptr;
  QComboBox* newBaud_ = nullptr;
  QSpinBox* minLimit_ = nullptr;
  QSpinBox* maxLimit_ = nullptr;
  QPushButton* scanButton_ = nullptr;
  QPushButton* setId_ = nullptr;
  QPushButton* setBaud_ = nullptr;
  QPushButton* setLimits_ = nullptr;
  QPushButton* torqueOff_ = nullptr;
  BackgroundTasks* tasks_ = nullptr;
  device::dxl::ScanResult scan_;
  bool scanned_ = false;
  bool busy_ = false;
};

}  // namespace ballcloth::widgets
