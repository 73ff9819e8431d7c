// Parameters: the bench geometry a, A, R (docs/model.md sections 1 and 8), the per-finger servo
// calibration (docs/hardware.md, "Slider mapping") and the fitted linear map k, B of section 4 for
// the current geometry. The fit runs on a background thread (BackgroundTasks) after the operator
// stops editing, with a determinate progress bar (grid inputs solved) and a Cancel button; a newer
// edit cancels a running fit and starts another. A cancelled or failed fit keeps the previous k, B.
#pragma once

#include <QWidget>
#include <array>
#include <memory>
#include <optional>
#include <string>

#include "device/dynamixel/fingertip_calibration.h"
#include "model/linear_map.h"
#include "model/params.h"

class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTimer;

namespace ballcloth::widgets {

class BackgroundTasks;
class TaskProgress;

class ParametersPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ParametersPanel(QWidget* parent = nullptr);

  model::Params params() const { return params_; }
  void setParams(const model::Params& p);  // starts a new fit
  device::dxl::FingertipCalibration calibration() const;
  void setCalibration(const device::dxl::FingertipCalibration& c);

  // The last fit that succeeded, for fitParams(); it stays while a newer fit runs, and after one
  // is cancelled or fails. Empty until the first fit succeeds.
  const std::optional<model::LinearFit>& fit() const { return fit_; }
  const model::Params& fitParams() const { return fitParams_; }
  // True when fit() belongs to params() (no edit since, no newer fit pending).
  bool fitIsCurrent() const;
  bool fitting() const { return fitting_; }
  // Starts fitting now instead of after the edit pause (tests, start-up).
  void fitNow();
  // Stops the running fit; the previous k, B stay. No refit until the next edit or fitNow().
  void cancelFit();
  // The inputs fitted over (default: the bench grid, 11 x 11 over +-20 mm); a finer grid fits more
  // slowly. Starts a new fit when it changes. Invalid grids are refused (returns the message).
  std::optional<std::string> setGrid(const model::Grid& g);
  const model::Grid& grid() const { return grid_; }

 signals:
  void paramsChanged(const ballcloth::model::Params& p);
  void calibrationChanged(const ballcloth::device::dxl::FingertipCalibration& c);
  void fitStarted(const ballcloth::model::Params& p);
  void fitFinished(const ballcloth::model::LinearFit& fit, const ballcloth::model::Params& p);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  struct FingerRow {
    QSpinBox* zeroTicks = nullptr;
    QComboBox* sign = nullptr;
    QDoubleSpinBox* mmPerTick = nullptr;
  };

  void onGeometryEdited();
  void onFitDone(const model::LinearFit& fit, const model::Params& p);
  void showProgress();
  void loadCalibrationFile();
  void saveCalibrationFile();
  void showFit();
  void retranslate();

  QDoubleSpinBox* a_ = nullptr;
  QDoubleSpinBox* A_ = nullptr;
  QDoubleSpinBox* R_ = nullptr;
  QLabel* geometryError_ = nullptr;
  QLabel* fitLabel_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QLabel* fitStatus_ = nullptr;  // running, cancelled or failed; the previous fit stays above
  QTimer* progressTimer_ = nullptr;
  QGroupBox* geometryBox_ = nullptr;
  QGroupBox* fitBox_ = nullptr;
  QGroupBox* calibrationBox_ = nullptr;
  std::array<QLabel*, 3> geometryLabels_{};
  std::array<QLabel*, 2> fingerLabels_{};
  std::array<QLabel*, 3> calibrationHeaders_{};
  std::array<FingerRow, 2> fingers_;
  QPushButton* loadCalibration_ = nullptr;
  QPushButton* saveCalibration_ = nullptr;
  QLabel* calibrationStatus_ = nullptr;
  QTimer* debounce_ = nullptr;
  BackgroundTasks* tasks_ = nullptr;

  model::Params params_;
  model::Grid grid_;
  std::optional<model::LinearFit> fit_;
  model::Params fitParams_;
  std::optional<model::LinearFit> lastFailure_;  // the last fit that failed or was cancelled
  std::shared_ptr<TaskProgress> fitProgress_;     // of the running fit
  bool fitting_ = false;
  bool refitPending_ = false;  // params changed while a fit was running
  bool updating_ = false;
  std::array<std::uint8_t, 2> servoIds_{1, 2};
};

}  // namespace ballcloth::widgets
