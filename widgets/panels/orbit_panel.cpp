#include "widgets/panels/orbit_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <numbers>
#include <vector>

namespace ballcloth::widgets {
namespace {

using model::OrbitType;

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// Shape parameter presets from docs/model.md section 7, in the units the panel shows (the line's
// angle in degrees, eta and kappa as plain numbers).
std::vector<std::pair<QString, double>> presetsFor(OrbitType t) {
  switch (t) {
    case OrbitType::kLine:
      return {{QStringLiteral("0°"), 0},
              {QStringLiteral("30°"), 30},
              {QStringLiteral("60°"), 60},
              {QStringLiteral("90°"), 90}};
    case OrbitType::kEllipse:
      return {{QStringLiteral("1/3"), 1.0 / 3},
              {QStringLiteral("2/3"), 2.0 / 3},
              {QStringLiteral("1"), 1.0},
              {QStringLiteral("4/3"), 4.0 / 3}};
    case OrbitType::kLissajous:
      return {{QStringLiteral("1/2"), 0.5},
              {QStringLiteral("2/3"), 2.0 / 3},
              {QStringLiteral("3/2"), 1.5},
              {QStringLiteral("2"), 2.0}};
    case OrbitType::kCircle:
      break;
  }
  return {};
}

}  // namespace

OrbitPanel::OrbitPanel(QWidget* parent) : QWidget(parent) {
  type_ = new QComboBox(this);
  type_->setObjectName(QStringLiteral("orbitType"));
  for (OrbitType t :
       {OrbitType::kLine, OrbitType::kEllipse, OrbitType::kLissajous, OrbitType::kCircle}) {
    type_->addItem(QString(), static_cast<int>(t));
  }
  param_ = new QDoubleSpinBox(this);
  param_->setDecimals(3);
  presets_ = new QComboBox(this);
  amplitude_ = new QDoubleSpinBox(this);
  amplitude_->setRange(0.5, 20.0);
  amplitude_->setDecimals(1);
  amplitude_->setSingleStep(0.5);
  amplitude_->setSuffix(QStringLiteral(" mm"));
  amplitude_->setValue(10.0);
  frequency_ = new QDoubleSpinBox(this);
  frequency_->setRange(0.05, 3.0);
  frequency_->setDecimals(2);
  frequency_->setSingleStep(0.05);
  frequency_->setSuffix(QStringLiteral(" Hz"));
  frequency_->setValue(0.5);
  periodLabel_ = new QLabel(this);

  typeLabel_ = new QLabel(this);
  paramLabel_ = new QLabel(this);
  presetsLabel_ = new QLabel(this);
  amplitudeLabel_ = new QLabel(this);
  frequencyLabel_ = new QLabel(this);
  auto* form = new QFormLayout(this);
  form->addRow(typeLabel_, type_);
  form->addRow(paramLabel_, param_);
  form->addRow(presetsLabel_, presets_);
  form->addRow(amplitudeLabel_, amplitude_);
  form->addRow(frequencyLabel_, frequency_);
  form->addRow(periodLabel_);
  learnBox_ = new QCheckBox(this);
  learnBox_->setObjectName(QStringLiteral("learnPath"));
  form->addRow(learnBox_);
  estimateLabel_ = new QLabel(this);
  estimate_ = new QComboBox(this);
  estimate_->setObjectName(QStringLiteral("contactEstimate"));
  for (device::ContactEstimate e : device::kContactEstimates) {
    estimate_->addItem(QString(), static_cast<int>(e));
  }
  form->addRow(estimateLabel_, estimate_);

  auto changed = [this] {
    if (updating_) return;
    const model::Orbit o = orbit();
    periodLabel_->setText(tr("Repeats every %1 s").arg(o.periodS(), 0, 'f', 2));
    emit orbitChanged(o);
  };
  connect(type_, &QComboBox::currentIndexChanged, this, [this, changed] {
    onTypeChanged();
    changed();
  });
  connect(param_, &QDoubleSpinBox::valueChanged, this, changed);
  connect(amplitude_, &QDoubleSpinBox::valueChanged, this, changed);
  connect(frequency_, &QDoubleSpinBox::valueChanged, this, changed);
  connect(presets_, &QComboBox::activated, this,
          [this](int index) { param_->setValue(presets_->itemData(index).toDouble()); });

  retranslate();
  type_->setCurrentIndex(type_->findData(static_cast<int>(OrbitType::kCircle)));
  onTypeChanged();
  changed();
}

bool OrbitPanel::learn() const { return learnBox_->isChecked(); }

void OrbitPanel::setLearn(bool on) { learnBox_->setChecked(on); }

device::ContactEstimate OrbitPanel::estimate() const {
  return static_cast<device::ContactEstimate>(estimate_->currentData().toInt());
}

void OrbitPanel::setEstimate(device::ContactEstimate e) {
  estimate_->setCurrentIndex(estimate_->findData(static_cast<int>(e)));
}

model::Orbit OrbitPanel::orbit() const {
  model::Orbit o;
  o.type = static_cast<OrbitType>(type_->currentData().toInt());
  o.param = o.type == OrbitType::kLine ? param_->value() / kDegPerRad : param_->value();
  o.amplitudeMm = amplitude_->value();
  o.fHz = frequency_->value();
  return o;
}

void OrbitPanel::setOrbit(const model::Orbit& o) {
  updating_ = true;
  type_->setCurrentIndex(type_->findData(static_cast<int>(o.type)));
  onTypeChanged();
  param_->setValue(o.type == OrbitType::kLine ? o.param * kDegPerRad : o.param);
  amplitude_->setValue(o.amplitudeMm);
  frequency_->setValue(o.fHz);
  updating_ = false;
  periodLabel_->setText(tr("Repeats every %1 s").arg(orbit().periodS(), 0, 'f', 2));
  emit orbitChanged(orbit());
}

void OrbitPanel::onTypeChanged() {
  const auto t = static_cast<OrbitType>(type_->currentData().toInt());
  const bool wasUpdating = updating_;
  updating_ = true;
  switch (t) {
    case OrbitType::kLine:
      paramLabel_->setText(tr("Direction φ"));
      param_->setRange(0.0, 180.0);
      param_->setSuffix(QStringLiteral("°"));
      param_->setSingleStep(5.0);
      break;
    case OrbitType::kEllipse:
      paramLabel_->setText(tr("Aspect η (Y/X)"));
      param_->setRange(0.05, 3.0);
      param_->setSuffix(QString());
      param_->setSingleStep(0.05);
      break;
    case OrbitType::kLissajous:
      paramLabel_->setText(tr("Frequency ratio κ"));
      param_->setRange(0.1, 4.0);
      param_->setSuffix(QString());
      param_->setSingleStep(0.1);
      break;
    case OrbitType::kCircle:
      paramLabel_->setText(tr("(no shape parameter)"));
      break;
  }
  const auto presets = presetsFor(t);
  presets_->clear();
  for (const auto& [label, value] : presets) presets_->addItem(label, value);
  if (!presets.empty()) param_->setValue(presets.front().second);
  param_->setEnabled(!presets.empty());
  presets_->setEnabled(!presets.empty());
  updating_ = wasUpdating;
}

void OrbitPanel::retranslate() {
  learnBox_->setText(tr("Learn the path (iterative learning)"));
  learnBox_->setToolTip(
      tr("Correct the commanded contact path cycle by cycle from the measured tracking error"));
  estimateLabel_->setText(tr("Contact estimate"));
  estimate_->setToolTip(
      tr("The estimate of the contact point the run's tracking figures use and "
         "the learning learns from"));
  for (int i = 0; i < estimate_->count(); ++i) {
    switch (static_cast<device::ContactEstimate>(estimate_->itemData(i).toInt())) {
      case device::ContactEstimate::kFused:
        estimate_->setItemText(i, tr("Fused (servos and gyro)"));
        break;
      case device::ContactEstimate::kGyro:
        estimate_->setItemText(i, tr("Gyro (dead reckoning)"));
        break;
      case device::ContactEstimate::kKinematic:
        estimate_->setItemText(i, tr("Kinematic (servo heights)"));
        break;
    }
  }
  type_->setItemText(0, tr("Line"));
  type_->setItemText(1, tr("Ellipse"));
  type_->setItemText(2, tr("Lissajous"));
  type_->setItemText(3, tr("Circle"));
  typeLabel_->setText(tr("Shape"));
  presetsLabel_->setText(tr("Paper's values"));
  amplitudeLabel_->setText(tr("Amplitude"));
  frequencyLabel_->setText(tr("Frequency f"));
  const bool wasUpdating = updating_;
  updating_ = true;
  const double value = param_->value();
  onTypeChanged();
  param_->setValue(value);
  updating_ = wasUpdating;
  periodLabel_->setText(tr("Repeats every %1 s").arg(orbit().periodS(), 0, 'f', 2));
}

void OrbitPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

}  // namespace ballcloth::widgets
