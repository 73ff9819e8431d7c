// The bench set-up page "IMU" (docs/hardware.md sections 6.4 and 6.6): find the IMU (baud, output
// rate, frames), set its output rate, and measure the gyro bias and the mounting tilt with the ball
// at rest. Each step opens the IMU port in the background (device/witmotion/imu_setup.h), runs and
// closes it; results go into the shared BenchSetupContext. A measurement the device layer refuses
// (the ball moved, the IMU stopped) is worded here and changes nothing.
#pragma once

#include <QWizardPage>

#include "widgets/common/background_tasks.h"
#include "widgets/setup/bench_setup_context.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace ballcloth::widgets {

class ImuSetupPage : public QWizardPage {
  Q_OBJECT

 public:
  // context must outlive the page.
  explicit ImuSetupPage(BenchSetupContext& context, QWidget* parent = nullptr);

  // For tests.
  QPushButton* detectButton() const { return detect_; }
  QPushButton* setRateButton() const { return setRate_; }
  QPushButton* biasButton() const { return bias_; }
  QPushButton* levelButton() const { return level_; }
  QComboBox* rateBox() const { return rate_; }
  QDoubleSpinBox* secondsBox() const { return seconds_; }
  QString infoText() const;
  QString biasText() const;
  QString levelText() const;
  QString statusText() const;
  bool busy() const { return busy_; }

 signals:
  void stepFinished();

 private:
  enum class Step { kDetect, kSetRate, kBias, kLevel };
  void start(Step step);
  void setBusy(bool busy);
  void setStatus(const QString& text, bool failure);

  BenchSetupContext& context_;
  BackgroundTasks tasks_;
  bool busy_ = false;
  QPushButton* detect_ = nullptr;
  QPushButton* setRate_ = nullptr;
  QPushButton* bias_ = nullptr;
  QPushButton* level_ = nullptr;
  QComboBox* rate_ = nullptr;
  QDoubleSpinBox* seconds_ = nullptr;
  QLabel* info_ = nullptr;
  QLabel* biasResult_ = nullptr;
  QLabel* levelResult_ = nullptr;
  QLabel* status_ = nullptr;
};

}  // namespace ballcloth::widgets
