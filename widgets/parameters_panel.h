// Parameters: the bench geometry a, A, R (docs/model.md sections 1 and 8), the per-finger servo
// calibration (docs/hardware.md, "Slider mapping") and the fitted linear map k, B of section 4 for
// the current geometry. The fit takes about a second of Ceres work, so it runs on a background
// thread (BackgroundTasks) after the operator stops editing; a newer edit supersedes a running fit.
#pragma once

#include <QWidget>
#include <array>
#include <optional>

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

class ParametersPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ParametersPanel(QWidget* parent = nullptr);

  model::Params params() const { return params_; }
  void setParams(const model::Params& p);  // starts a new fit
  device::dxl::FingertipCalibration calibration() const;
  void setCalibration(const device::dxl::FingertipCalibration& c);

  // The last fit that finished for the current params; empty while fitting or after an edit.
  const std::optional<model::LinearFit>& fit() const { return fit_; }
  bool fitting() const { return fitting_; }
  // Starts fitting now instead of after the edit pause (tests, start-up).
  void fitNow();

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
  std::optional<model::LinearFit> fit_;
  bool fitting_ = false;
  bool refitPending_ = false;  // params changed while a fit was running
  bool updating_ = false;
  std::array<std::uint8_t, 2> servoIds_{1, 2};
};

}  // namespace ballcloth::widgets
