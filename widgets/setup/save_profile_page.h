// The bench set-up page "Save profile": shows what the set-up found (ports, bauds, servo ids, zero,
// signs, mm per tick, IMU rate, bias and tilt) and saves it as a bench profile
// (device/hand/bench_profile.h) in the background. An existing file at the path is read first and
// its geometry and bench model kept; a damaged one is not overwritten unless the operator saves
// again after being told.
#pragma once

#include <QWizardPage>

#include "widgets/common/background_tasks.h"
#include "widgets/setup/bench_setup_context.h"

class QLabel;
class QLineEdit;
class QPushButton;

namespace ballcloth::widgets {

class SaveProfilePage : public QWizardPage {
  Q_OBJECT

 public:
  // context must outlive the page; path: where to save, e.g. the profile in use.
  SaveProfilePage(BenchSetupContext& context, const QString& path, QWidget* parent = nullptr);

  void initializePage() override;
  bool isComplete() const override { return saved_; }

  // For tests.
  QLineEdit* pathEdit() const { return path_; }
  QPushButton* saveButton() const { return save_; }
  QString summaryText() const;
  QString statusText() const;
  bool busy() const { return busy_; }

 signals:
  void stepFinished();
  // The profile was written to path.
  void saved(const QString& path);

 private:
  void refreshSummary();
  void save();
  void setStatus(const QString& text, bool failure);

  BenchSetupContext& context_;
  BackgroundTasks tasks_;
  bool busy_ = false;
  bool saved_ = false;
  QString overwriteConfirmed_;  // a damaged file at this path may be replaced
  QLineEdit* path_ = nullptr;
  QPushButton* browse_ = nullptr;
  QPushButton* save_ = nullptr;
  QLabel* summary_ = nullptr;
  QLabel* status_ = nullptr;
};

}  // namespace ballcloth::widgets
