// Parameters: the bench geometry a, A, R (docs/model.md sections 1 and 8), the per-finger servo
// calibration (docs/hardware.md, "Slider mapping") and the fitted linear map k, B of section 4 for
// the current geometry. The panel only shows and edits: it asks for a fit (fitRequested) once the
// operator stops editing, and for calibration files to be read or written; whoever does that work
// (the app's FitService and CalibrationStore) reports back through the show...() slots. While a fit
// runs it shows a determinate progress bar (grid inputs solved) and a Cancel button; a cancelled or
// failed fit keeps the previous k, B.
#pragma once

#include <QString>
#include <QWidget>
#include <array>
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

class ParametersPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ParametersPanel(QWidget* parent = nullptr);

  model::Params params() const { return params_; }
  void setParams(const model::Params& p);  // asks for a new fit after the edit pause
  device::dxl::FingertipCalibration calibration() const;
  void setCalibration(const device::dxl::FingertipCalibration& c);

  // The last fit that succeeded, for fitParams(); it stays while a newer fit runs, and after one
  // is cancelled or fails. Empty until the first fit succeeds.
  const std::optional<model::LinearFit>& fit() const { return fit_; }
  const model::Params& fitParams() const { return fitParams_; }
  // True when fit() belongs to params() (no edit since, no newer fit pending).
  bool fitIsCurrent() const;
  // Between showFitStarted() and showFitFinished().
  bool fitting() const { return fitting_; }
  // Asks for a fit now instead of after the edit pause (tests, start-up).
  void fitNow();
  // Asks to stop the running fit (the Cancel button); the previous k, B stay.
  void cancelFit();
  // The inputs fitted over (default: the bench grid, 11 x 11 over +-20 mm); a finer grid fits more
  // slowly. Asks for a new fit when it changes. Invalid grids are refused (returns the message).
  std::optional<std::string> setGrid(const model::Grid& g);
  const model::Grid& grid() const { return grid_; }

 public slots:
  // What the fitter reports.
  void showFitStarted(const ballcloth::model::Params& p);
  void showFitProgress(int solved, int total);
  void showFitFinished(const ballcloth::model::LinearFit& fit, const ballcloth::model::Params& p);
  // What the calibration store reports.
  void showCalibrationLoaded(const QString& path,
                             const ballcloth::device::dxl::FingertipCalibration& c);
  void showCalibrationLoadFailed(const QString& path, const QString& error);
  void showCalibrationSaved(const QString& path);
  void showCalibrationSaveFailed(const QString& path, const QString& error);

 signals:
  void paramsChanged(const ballcloth::model::Params& p);
  void calibrationChanged(const ballcloth::device::dxl::FingertipCalibration& c);
  void fitRequested(const ballcloth::model::Params& p, const ballcloth::model::Grid& g);
  void fitCancelRequested();
  void calibrationLoadRequested(const QString& path);
  void calibrationSaveRequested(const QString& path,
                                const ballcloth::device::dxl::FingertipCalibration& c);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  struct FingerRow {
    QSpinBox* zeroTicks = nullptr;
    QComboBox* sign = nullptr;
    QDoubleSpinBox* mmPerTick = nullptr;
  };

  void onGeometryEdited();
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

  model::Params params_;
  model::Grid grid_;
  std::optional<model::LinearFit> fit_;
  model::Params fitParams_;
  std::optional<model::LinearFit> lastFailure_;  // the last fit that failed or was cancelled
  bool fitting_ = false;
  bool cancelRequested_ = false;  // for the running fit
  bool updating_ = false;
  std::array<std::uint8_t, 2> servoIds_{1, 2};
};

}  // namespace ballcloth::widgets
