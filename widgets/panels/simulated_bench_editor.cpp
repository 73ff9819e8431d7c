#include "widgets/panels/simulated_bench_editor.h"

#include <QComboBox>
#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSignalBlocker>
#include <cmath>
#include <optional>

#include "widgets/common/field_number.h"
#include "widgets/panels/physics_settings_fields.h"

namespace ballcloth::widgets {
namespace {

constexpr const char* kCustom = "custom";

QString text(double v) { return fieldNumberText(v); }
std::optional<double> parse(const QString& s) { return parseFieldNumber(s); }

void setLength(QLineEdit* e, const std::optional<double>& v) {
  e->setText(v ? text(*v) : QString());
}

}  // namespace

SimulatedBenchEditor::SimulatedBenchEditor(QWidget* parent) : QWidget(parent) {
  preset_ = new QComboBox(this);
  preset_->setObjectName(QStringLiteral("benchPreset"));
  // The item texts are long in some languages: the dock must not widen for them.
  preset_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  preset_->setMinimumContentsLength(12);
  for (const std::string& name : device::benchPresetNames()) {
    preset_->addItem(QString(), QString::fromStdString(name));
  }
  preset_->addItem(QString(), QString::fromLatin1(kCustom));
  note_ = new QLabel(this);
  note_->setWordWrap(true);
  note_->setObjectName(QStringLiteral("benchPresetNote"));
  error_ = new QLabel(this);
  error_->setWordWrap(true);
  error_->setObjectName(QStringLiteral("benchError"));
  error_->setStyleSheet(QStringLiteral("color: #b00020;"));
  error_->hide();

  form_ = new QFormLayout(this);
  form_->setContentsMargins(0, 0, 0, 0);
  form_->addRow(new QLabel(this), preset_);  // each label's text is set in retranslate()
  form_->addRow(note_);
  // The ranges are BenchModel's validate() (device/simulation/bench_model.cpp).
  spin_ = addField("benchSpinEfficiency", 0.0, 1.0, true);
  roll_ = addField("benchRollEfficiency", 0.0, 1.0, true);
  a_ = addField("benchA", 0.0, 1000.0, true, true);
  A_ = addField("benchBigA", 0.0, 1000.0, true, true);
  R_ = addField("benchR", 0.0, 1000.0, true, true);
  lag_ = addField("benchServoLag", 0.0, 1.0, false);
  backlash_ = addField("benchBacklash", 0.0, 5.0, false);
  noise_ = addField("benchGyroNoise", 0.0, 100.0, false);
  biasX_ = addField("benchGyroBiasX", -100.0, 100.0, false);
  biasY_ = addField("benchGyroBiasY", -100.0, 100.0, false);
  biasZ_ = addField("benchGyroBiasZ", -100.0, 100.0, false);
  accNoise_ = addField("benchAccNoise", 0.0, 1.0, false);
  imuRate_ = addField("benchImuRate", 0.0, 1000.0, true);
  physics_ = new PhysicsSettingsFields(this);
  form_->addRow(physics_);
  connect(physics_, &PhysicsSettingsFields::edited, this, &SimulatedBenchEditor::fieldEdited);
  form_->addRow(error_);

  connect(preset_, &QComboBox::activated, this, &SimulatedBenchEditor::choosePreset);
  showValues(base_);
  retranslate();
}

QLineEdit* SimulatedBenchEditor::addField(const char* name, double min, double max, bool minOpen,
                                          bool optional) {
  auto* e = new QLineEdit(this);
  e->setObjectName(QString::fromLatin1(name));
  e->setMaximumWidth(110);
  fields_.push_back(Field{e, min, max, minOpen, optional});
  form_->addRow(new QLabel(this), e);
  connect(e, &QLineEdit::textEdited, this, &SimulatedBenchEditor::fieldEdited);
  return e;
}

void SimulatedBenchEditor::choosePreset(int index) {
  const std::string name = preset_->itemData(index).toString().toStdString();
  if (name != kCustom) {
    base_ = device::benchPreset(name).value_or(device::BenchModel{});
    showValues(base_);
  }
  retranslate();
  emit benchChanged();
}

void SimulatedBenchEditor::fieldEdited() {
  preset_->setCurrentIndex(preset_->findData(QString::fromLatin1(kCustom)));
  retranslate();
  emit benchChanged();
}

void SimulatedBenchEditor::showValues(const device::BenchModel& b) {
  spin_->setText(text(b.spinEfficiency));
  roll_->setText(text(b.rollEfficiency));
  setLength(a_, b.a);
  setLength(A_, b.A);
  setLength(R_, b.R);
  lag_->setText(text(b.servoLagS));
  backlash_->setText(text(b.backlashMm));
  noise_->setText(text(b.gyroNoiseDps));
  biasX_->setText(text(b.gyroBiasDps.x()));
  biasY_->setText(text(b.gyroBiasDps.y()));
  biasZ_->setText(text(b.gyroBiasDps.z()));
  accNoise_->setText(text(b.accNoiseG));
  imuRate_->setText(text(b.imuRateHz));
  physics_->setSettings(b.physics);
}

device::BenchModel SimulatedBenchEditor::bench() const {
  device::BenchModel b = base_;
  const auto take = [](const QLineEdit* e, double& v) {
    if (auto x = parse(e->text())) v = *x;
  };
  const auto takeLength = [](const QLineEdit* e, std::optional<double>& v) {
    if (e->text().trimmed().isEmpty()) {
      v.reset();
    } else if (auto x = parse(e->text())) {
      v = *x;
    }
  };
  take(spin_, b.spinEfficiency);
  take(roll_, b.rollEfficiency);
  takeLength(a_, b.a);
  takeLength(A_, b.A);
  takeLength(R_, b.R);
  take(lag_, b.servoLagS);
  take(backlash_, b.backlashMm);
  take(noise_, b.gyroNoiseDps);
  take(biasX_, b.gyroBiasDps.x());
  take(biasY_, b.gyroBiasDps.y());
  take(biasZ_, b.gyroBiasDps.z());
  take(accNoise_, b.accNoiseG);
  take(imuRate_, b.imuRateHz);
  b.physics = physics_->settings();
  // Values that repeat the preset's are the preset, whatever the choice says.
  if (!(b == base_)) b.preset = base_.preset + "+overrides";
  return b;
}

void SimulatedBenchEditor::setBench(const device::BenchModel& b) {
  const std::string name = b.preset.substr(0, b.preset.find('+'));
  base_ = device::benchPreset(name).value_or(device::BenchModel{});
  const bool custom = b.preset.find('+') != std::string::npos;
  const int index = preset_->findData(custom ? QString::fromLatin1(kCustom)
                                             : QString::fromStdString(base_.preset));
  {
    const QSignalBlocker block(preset_);
    preset_->setCurrentIndex(index);
  }
  showValues(b);
  retranslate();
}

QString SimulatedBenchEditor::presetChoice() const { return preset_->currentData().toString(); }

bool SimulatedBenchEditor::physicsPlant() const {
  return base_.plant == device::PlantKind::kPhysics;
}

QString SimulatedBenchEditor::rangeText(const Field& f) const {
  return QStringLiteral("%1%2, %3]")
      .arg(f.minOpen ? QStringLiteral("(") : QStringLiteral("["), text(f.min), text(f.max));
}

QString SimulatedBenchEditor::fieldError(const Field& f) const {
  const QString t = f.edit->text().trimmed();
  if (t.isEmpty()) {
    if (f.optional) return {};
    return tr("%1: enter a value in %2.").arg(fieldLabel(f.edit), rangeText(f));
  }
  const std::optional<double> v = parse(t);
  if (!v) return tr("%1: \"%2\" is not a number.").arg(fieldLabel(f.edit), t);
  if (*v < f.min || (f.minOpen && *v == f.min) || *v > f.max) {
    return tr("%1: %2 is out of range; it must be in %3.").arg(fieldLabel(f.edit), t, rangeText(f));
  }
  return {};
}

QString SimulatedBenchEditor::error() const {
  for (const Field& f : fields_) {
    if (QString e = fieldError(f); !e.isEmpty()) return e;
  }
  if (physicsPlant()) {
    if (QString e = physics_->error(); !e.isEmpty()) return e;
  }
  // Each length is in range, but together with the planner's they may make no hand.
  if (auto e = device::validate(bench())) {
    return tr("Bench a, A and R do not make a valid hand together: %1")
        .arg(QString::fromStdString(*e));
  }
  return {};
}

QString SimulatedBenchEditor::fieldLabel(const QLineEdit* edit) const {
  if (edit == spin_) return tr("Spin efficiency");
  if (edit == roll_) return tr("Roll efficiency");
  if (edit == a_) return tr("Bench a (mm)");
  if (edit == A_) return tr("Bench A (mm)");
  if (edit == R_) return tr("Bench R (mm)");
  if (edit == lag_) return tr("Servo lag (s)");
  if (edit == backlash_) return tr("Backlash (mm)");
  if (edit == noise_) return tr("Gyro noise (°/s)");
  if (edit == biasX_) return tr("Gyro bias X (°/s)");
  if (edit == biasY_) return tr("Gyro bias Y (°/s)");
  if (edit == biasZ_) return tr("Gyro bias Z (°/s)");
  if (edit == accNoise_) return tr("Accelerometer noise (g)");
  return tr("IMU rate (Hz)");
}

void SimulatedBenchEditor::retranslate() {
  const auto name = [this](const char* preset, const QString& text) {
    preset_->setItemText(preset_->findData(QString::fromLatin1(preset)), text);
  };
  name("ideal", tr("Ideal (the planner's own model)"));
  name("paper", tr("Paper (a calibrated model, not data)"));
  name("physics", tr("Physics (MuJoCo, a model, not data)"));
  name(kCustom, tr("Custom"));
  const QString choice = presetChoice();
  const bool physics = physicsPlant();
  if (physics) {
    note_->setText(
        tr("The physics bench is a model, not data: MuJoCo's ball on a lattice cloth, "
           "its settings measured for convergence and speed, tuned to nothing measured "
           "on a bench. Spin and roll losses emerge from the contact."));
  } else if (choice == QLatin1String("paper") ||
             (choice == QLatin1String(kCustom) && base_.preset == "paper")) {
    note_->setText(
        tr("The paper preset is a calibrated model: its values are tuned so that the "
           "simulation reproduces the losses the paper measured. It is not data from "
           "any bench."));
  } else if (choice == QLatin1String(kCustom)) {
    note_->setText(tr("Custom values: a model of a bench, not data."));
  } else {
    note_->setText(tr("The simulated ball does what the planner's model says."));
  }
  if (auto* l = qobject_cast<QLabel*>(form_->labelForField(preset_))) l->setText(tr("Bench model"));
  for (const Field& f : fields_) {
    if (auto* l = qobject_cast<QLabel*>(form_->labelForField(f.edit))) {
      l->setText(fieldLabel(f.edit));
    }
    f.edit->setToolTip(tr("Range %1").arg(rangeText(f)));
  }
  for (std::size_t i = 2; i <= 4; ++i) {  // a, A, R
    fields_[i].edit->setPlaceholderText(tr("planner's"));
    fields_[i].edit->setToolTip(
        tr("Range %1; empty: the planner's value").arg(rangeText(fields_[i])));
  }
  spin_->setToolTip(tr("The ball's spin about the vertical as a fraction of what its real rolling "
                       "implies; range %1")
                        .arg(rangeText(fields_[0])));
  roll_->setToolTip(tr("Micro-slip: the ball's horizontal rotation as a fraction of what the "
                       "contact point's motion implies; range %1")
                        .arg(rangeText(fields_[1])));
  accNoise_->setToolTip(tr("White noise of the IMU's accelerometer (1 sigma per axis); it reaches "
                           "the IMU's own roll and pitch through their fusion; range %1")
                            .arg(rangeText(fields_[11])));
  physics_->setVisible(physics);
  spin_->setEnabled(!physics);
  roll_->setEnabled(!physics);
  if (physics) {
    const QString why =
        tr("On a physics bench the spin and roll losses emerge from the contact: "
           "there is no efficiency to set.");
    spin_->setToolTip(why);
    roll_->setToolTip(why);
  }
  const QString e = error();
  error_->setText(e);
  error_->setVisible(!e.isEmpty());
}

void SimulatedBenchEditor::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

}  // namespace ballcloth::widgets
