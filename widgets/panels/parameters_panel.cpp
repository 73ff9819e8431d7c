#include "widgets/panels/parameters_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QStringList>
#include <QTimer>
#include <QVBoxLayout>

#include "widgets/common/device_text.h"
#include "widgets/common/model_text.h"

namespace ballcloth::widgets {
namespace {

// Wait this long after the last edit before fitting, so that typing "105" fits once, not thrice.
constexpr int kFitDebounceMs = 400;

bool sameGeometry(const model::Params& x, const model::Params& y) {
  return x.a == y.a && x.A == y.A && x.R == y.R;
}

QDoubleSpinBox* lengthBox(QWidget* parent, double lo, double hi, const char* name) {
  auto* box = new QDoubleSpinBox(parent);
  box->setRange(lo, hi);
  box->setDecimals(1);
  box->setSingleStep(1.0);
  box->setSuffix(QStringLiteral(" mm"));
  box->setKeyboardTracking(false);
  box->setObjectName(QString::fromLatin1(name));
  return box;
}

}  // namespace

ParametersPanel::ParametersPanel(QWidget* parent) : QWidget(parent) {
  debounce_ = new QTimer(this);
  debounce_->setSingleShot(true);
  debounce_->setInterval(kFitDebounceMs);
  connect(debounce_, &QTimer::timeout, this, &ParametersPanel::fitNow);

  // Geometry.
  geometryBox_ = new QGroupBox(this);
  a_ = lengthBox(geometryBox_, 35.0, 105.0, "paramA");  // the trident link's range
  A_ = lengthBox(geometryBox_, 20.0, 500.0, "paramClothA");
  R_ = lengthBox(geometryBox_, 2.0, 100.0, "paramR");
  geometryError_ = new QLabel(geometryBox_);
  geometryError_->setWordWrap(true);
  geometryError_->setStyleSheet(QStringLiteral("color: #c62828;"));
  auto* geometry = new QFormLayout(geometryBox_);
  const std::array<QDoubleSpinBox*, 3> boxes{a_, A_, R_};
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    geometryLabels_[i] = new QLabel(geometryBox_);
    geometry->addRow(geometryLabels_[i], boxes[i]);
    connect(boxes[i], &QDoubleSpinBox::valueChanged, this, &ParametersPanel::onGeometryEdited);
  }
  geometry->addRow(geometryError_);

  // Fitted map.
  fitBox_ = new QGroupBox(this);
  fitLabel_ = new QLabel(fitBox_);
  fitLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  fitLabel_->setObjectName(QStringLiteral("fitResult"));
  fitLabel_->setWordWrap(true);
  fitStatus_ = new QLabel(fitBox_);
  fitStatus_->setObjectName(QStringLiteral("fitStatus"));
  fitStatus_->setWordWrap(true);
  progress_ = new QProgressBar(fitBox_);
  progress_->setObjectName(QStringLiteral("fitProgress"));
  progress_->setRange(0, 0);  // busy until the fit reports its grid size
  cancel_ = new QPushButton(fitBox_);
  cancel_->setObjectName(QStringLiteral("cancelFit"));
  connect(cancel_, &QPushButton::clicked, this, &ParametersPanel::cancelFit);
  auto* progressRow = new QHBoxLayout;
  progressRow->addWidget(progress_, 1);
  progressRow->addWidget(cancel_);
  auto* fitLayout = new QVBoxLayout(fitBox_);
  fitLayout->addWidget(fitLabel_);
  fitLayout->addWidget(fitStatus_);
  fitLayout->addLayout(progressRow);

  // Calibration.
  calibrationBox_ = new QGroupBox(this);
  auto* grid = new QGridLayout;
  for (std::size_t h = 0; h < calibrationHeaders_.size(); ++h) {
    calibrationHeaders_[h] = new QLabel(calibrationBox_);
    grid->addWidget(calibrationHeaders_[h], 0, static_cast<int>(h) + 1);
  }
  for (std::size_t i = 0; i < fingers_.size(); ++i) {
    FingerRow& row = fingers_[i];
    fingerLabels_[i] = new QLabel(calibrationBox_);
    row.zeroTicks = new QSpinBox(calibrationBox_);
    row.zeroTicks->setRange(0, 4095);
    row.sign = new QComboBox(calibrationBox_);
    row.sign->addItem(QStringLiteral("+1"), 1);
    row.sign->addItem(QStringLiteral("−1"), -1);
    row.mmPerTick = new QDoubleSpinBox(calibrationBox_);
    row.mmPerTick->setDecimals(5);
    row.mmPerTick->setRange(0.00001, 1.0);
    row.mmPerTick->setSingleStep(0.0001);
    const int r = static_cast<int>(i) + 1;
    grid->addWidget(fingerLabels_[i], r, 0);
    grid->addWidget(row.zeroTicks, r, 1);
    grid->addWidget(row.sign, r, 2);
    grid->addWidget(row.mmPerTick, r, 3);
    auto edited = [this] {
      if (!updating_) emit calibrationChanged(calibration());
    };
    connect(row.zeroTicks, &QSpinBox::valueChanged, this, edited);
    connect(row.sign, &QComboBox::currentIndexChanged, this, edited);
    connect(row.mmPerTick, &QDoubleSpinBox::valueChanged, this, edited);
  }
  loadCalibration_ = new QPushButton(calibrationBox_);
  saveCalibration_ = new QPushButton(calibrationBox_);
  calibrationStatus_ = new QLabel(calibrationBox_);
  calibrationStatus_->setWordWrap(true);
  connect(loadCalibration_, &QPushButton::clicked, this, &ParametersPanel::loadCalibrationFile);
  connect(saveCalibration_, &QPushButton::clicked, this, &ParametersPanel::saveCalibrationFile);
  auto* files = new QHBoxLayout;
  files->addWidget(loadCalibration_);
  files->addWidget(saveCalibration_);
  files->addStretch(1);
  auto* calibrationLayout = new QVBoxLayout(calibrationBox_);
  calibrationLayout->addLayout(grid);
  calibrationLayout->addLayout(files);
  calibrationLayout->addWidget(calibrationStatus_);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(geometryBox_);
  layout->addWidget(fitBox_);
  layout->addWidget(calibrationBox_);
  layout->addStretch(1);

  setCalibration({});
  retranslate();
  setParams(params_);
}

void ParametersPanel::setParams(const model::Params& p) {
  updating_ = true;
  a_->setValue(p.a);
  A_->setValue(p.A);
  R_->setValue(p.R);
  updating_ = false;
  params_ = p;
  onGeometryEdited();
}

device::dxl::FingertipCalibration ParametersPanel::calibration() const {
  device::dxl::FingertipCalibration c;
  for (std::size_t i = 0; i < fingers_.size(); ++i) {
    c.fingers[i].servoId = servoIds_[i];
    c.fingers[i].zeroTicks = fingers_[i].zeroTicks->value();
    c.fingers[i].sign = fingers_[i].sign->currentData().toInt();
    c.fingers[i].mmPerTick = fingers_[i].mmPerTick->value();
  }
  return c;
}

void ParametersPanel::setCalibration(const device::dxl::FingertipCalibration& c) {
  updating_ = true;
  for (std::size_t i = 0; i < fingers_.size(); ++i) {
    servoIds_[i] = c.fingers[i].servoId;
    fingers_[i].zeroTicks->setValue(c.fingers[i].zeroTicks);
    fingers_[i].sign->setCurrentIndex(fingers_[i].sign->findData(c.fingers[i].sign));
    fingers_[i].mmPerTick->setValue(c.fingers[i].mmPerTick);
  }
  updating_ = false;
  emit calibrationChanged(calibration());
}

void ParametersPanel::onGeometryEdited() {
  if (updating_) return;
  model::Params p = params_;
  p.a = a_->value();
  p.A = A_->value();
  p.R = R_->value();
  if (const QString error = ModelText::params(p); !error.isEmpty()) {
    geometryError_->setText(tr("Not a usable geometry: %1").arg(error));
    geometryError_->show();
    return;  // keep the last good params
  }
  geometryError_->hide();
  params_ = p;
  emit paramsChanged(params_);
  debounce_->start();
  showFit();
}

bool ParametersPanel::fitIsCurrent() const {
  return fit_ && !fitting_ && !debounce_->isActive() && sameGeometry(fitParams_, params_);
}

std::optional<std::string> ParametersPanel::setGrid(const model::Grid& g) {
  if (auto error = model::validate(g)) return error;
  if (g.range == grid_.range && g.step == grid_.step) return std::nullopt;
  grid_ = g;
  fitNow();
  return std::nullopt;
}

void ParametersPanel::fitNow() {
  debounce_->stop();
  emit fitRequested(params_, grid_);
  showFit();
}

void ParametersPanel::cancelFit() {
  if (!fitting_ || cancelRequested_) return;
  cancelRequested_ = true;
  emit fitCancelRequested();
  showFit();
}

void ParametersPanel::showFitStarted(const model::Params&) {
  fitting_ = true;
  cancelRequested_ = false;
  progress_->setRange(0, 0);  // busy until the fit reports its grid size
  showFit();
}

void ParametersPanel::showFitProgress(int solved, int total) {
  if (!fitting_ || total <= 0) return;
  progress_->setRange(0, total);
  progress_->setValue(solved);
}

void ParametersPanel::showFitFinished(const model::LinearFit& fit, const model::Params& p) {
  fitting_ = false;
  cancelRequested_ = false;
  if (fit.ok) {
    fit_ = fit;
    fitParams_ = p;
    lastFailure_.reset();
  } else {
    lastFailure_ = fit;
  }
  showFit();
}

void ParametersPanel::showFit() {
  const bool busy = fitting_ || debounce_->isActive();
  progress_->setVisible(busy);
  cancel_->setVisible(fitting_);
  cancel_->setEnabled(fitting_ && !cancelRequested_);
  if (fitting_) progress_->setFormat(tr("%v of %m inputs"));
  if (fit_) {
    fitLabel_->setText(ModelText::linearFit(*fit_));
  } else {
    fitLabel_->setText(tr("No fit yet."));
  }
  QStringList status;
  if (busy) {
    status << tr("Fitting k and B for a = %1 mm, R = %2 mm…")
                  .arg(params_.a, 0, 'f', 1)
                  .arg(params_.R, 0, 'f', 1);
  } else if (lastFailure_) {
    status << (lastFailure_->status == model::FitStatus::kCancelled
                   ? ModelText::fitStatus(*lastFailure_)
                   : tr("Fit failed: %1").arg(ModelText::fitStatus(*lastFailure_)));
  }
  if (fit_ && !sameGeometry(fitParams_, params_)) {
    status << tr("The k and B shown are for a = %1 mm, A = %2 mm, R = %3 mm.")
                  .arg(fitParams_.a, 0, 'f', 1)
                  .arg(fitParams_.A, 0, 'f', 1)
                  .arg(fitParams_.R, 0, 'f', 1);
  }
  fitStatus_->setText(status.join(QLatin1Char('\n')));
  fitStatus_->setVisible(!status.isEmpty());
}

void ParametersPanel::loadCalibrationFile() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Load calibration"), QString(),
                                                    tr("Calibration (*.json)"));
  if (!path.isEmpty()) emit calibrationLoadRequested(path);
}

void ParametersPanel::saveCalibrationFile() {
  const device::dxl::FingertipCalibration c = calibration();
  // Checked before the file dialog, so the operator fixes the values before choosing a file.
  if (const auto problem = device::dxl::checkCalibration(c)) {
    calibrationStatus_->setText(tr("Not saved: %1").arg(DeviceText::calibrationProblem(*problem)));
    return;
  }
  const QString path = QFileDialog::getSaveFileName(this, tr("Save calibration"),
                                                    QStringLiteral("calibration.json"),
                                                    tr("Calibration (*.json)"));
  if (!path.isEmpty()) emit calibrationSaveRequested(path, c);
}

void ParametersPanel::showCalibrationLoaded(const QString& path,
                                            const device::dxl::FingertipCalibration& c) {
  setCalibration(c);
  calibrationStatus_->setText(tr("Loaded %1").arg(path));
}

void ParametersPanel::showCalibrationLoadFailed(const QString& path, const QString& error) {
  calibrationStatus_->setText(tr("Could not load %1: %2").arg(path, error));
}

void ParametersPanel::showCalibrationSaved(const QString& path) {
  calibrationStatus_->setText(tr("Saved %1").arg(path));
}

void ParametersPanel::showCalibrationSaveFailed(const QString& path, const QString& error) {
  calibrationStatus_->setText(tr("Could not save %1: %2").arg(path, error));
}

void ParametersPanel::retranslate() {
  geometryBox_->setTitle(tr("Geometry"));
  geometryLabels_[0]->setText(tr("Fingertip spacing a"));
  geometryLabels_[1]->setText(tr("Cloth side A"));
  geometryLabels_[2]->setText(tr("Ball radius R"));
  fitBox_->setTitle(tr("Linear map Xc = k B u"));
  cancel_->setText(tr("Cancel"));
  calibrationBox_->setTitle(tr("Servo calibration"));
  calibrationHeaders_[0]->setText(tr("Zero (ticks)"));
  calibrationHeaders_[1]->setText(tr("Sign"));
  calibrationHeaders_[2]->setText(tr("mm per tick"));
  fingerLabels_[0]->setText(tr("Finger 1"));
  fingerLabels_[1]->setText(tr("Finger 2"));
  loadCalibration_->setText(tr("Load…"));
  saveCalibration_->setText(tr("Save…"));
  showFit();
}

void ParametersPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

}  // namespace ballcloth::widgets
