#include "widgets/panels/physics_settings_fields.h"

#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QSpinBox>
#include <cmath>

#include "widgets/common/field_number.h"

namespace ballcloth::widgets {

using device::PhysicsSetting;

PhysicsSettingsFields::PhysicsSettingsFields(QWidget* parent) : QGroupBox(parent) {
  setObjectName(QStringLiteral("physicsSettings"));
  form_ = new QFormLayout(this);
  for (const device::PhysicsSettingInfo& info : device::physicsSettingInfos()) {
    Field f{info};
    QWidget* w = nullptr;
    if (info.integer) {
      f.spin = new QSpinBox(this);
      f.spin->setRange(static_cast<int>(info.min), static_cast<int>(info.max));
      connect(f.spin, &QSpinBox::valueChanged, this, &PhysicsSettingsFields::edited);
      w = f.spin;
    } else {
      f.edit = new QLineEdit(this);
      connect(f.edit, &QLineEdit::textEdited, this, &PhysicsSettingsFields::edited);
      w = f.edit;
    }
    w->setObjectName(QStringLiteral("physics_") + QString::fromLatin1(info.key));
    w->setMaximumWidth(110);
    form_->addRow(new QLabel(this), w);  // each label's text is set in retranslate()
    fields_.push_back(f);
  }
  setSettings(shown_);
  retranslate();
}

device::PhysicsSettings PhysicsSettingsFields::settings() const {
  device::PhysicsSettings s = shown_;
  for (const Field& f : fields_) {
    if (f.spin != nullptr) {
      device::setValue(s, f.info.setting, f.spin->value());
    } else if (auto v = parseFieldNumber(f.edit->text())) {
      device::setValue(s, f.info.setting, *v);
    }
  }
  return s;
}

void PhysicsSettingsFields::setSettings(const device::PhysicsSettings& s) {
  shown_ = s;
  for (const Field& f : fields_) {
    const double v = device::value(s, f.info.setting);
    if (f.spin != nullptr) {
      const QSignalBlocker block(f.spin);
      f.spin->setValue(static_cast<int>(std::lround(v)));
    } else {
      f.edit->setText(fieldNumberText(v));
    }
  }
}

QString PhysicsSettingsFields::rangeText(const device::PhysicsSettingInfo& info) const {
  return QStringLiteral("[%1, %2]").arg(fieldNumberText(info.min), fieldNumberText(info.max));
}

QString PhysicsSettingsFields::error() const {
  for (const Field& f : fields_) {
    if (f.edit == nullptr) continue;
    const QString t = f.edit->text().trimmed();
    if (t.isEmpty()) {
      return tr("%1: enter a value in %2.").arg(settingLabel(f.info.setting), rangeText(f.info));
    }
    if (!parseFieldNumber(t)) {
      return tr("%1: \"%2\" is not a number.").arg(settingLabel(f.info.setting), t);
    }
  }
  if (auto p = device::checkPhysicsSettings(settings())) {
    return tr("%1: %2 is out of range; it must be in %3.")
        .arg(settingLabel(p->setting), fieldNumberText(p->value),
             rangeText(device::info(p->setting)));
  }
  return {};
}

QString PhysicsSettingsFields::settingLabel(PhysicsSetting s) {
  switch (s) {
    case PhysicsSetting::kLatticeDivisions:
      return tr("Lattice divisions");
    case PhysicsSetting::kMemberShells:
      return tr("Member shells");
    case PhysicsSetting::kTimestep:
      return tr("Timestep (s)");
    case PhysicsSetting::kSolverIterations:
      return tr("Solver iterations");
    case PhysicsSetting::kSolverTolerance:
      return tr("Solver tolerance");
    case PhysicsSetting::kSlidingFriction:
      return tr("Sliding friction");
    case PhysicsSetting::kTorsionalFriction:
      return tr("Torsional friction (mm)");
    case PhysicsSetting::kClothMass:
      return tr("Cloth mass (kg)");
    case PhysicsSetting::kNodeDamping:
      return tr("Node damping (N s/m)");
    case PhysicsSetting::kNodeArmature:
      return tr("Node armature (kg)");
    case PhysicsSetting::kConstraintTimeConstant:
      return tr("Constraint time constant (s)");
    case PhysicsSetting::kConstraintImpedance:
      return tr("Constraint impedance");
    case PhysicsSetting::kBallInertiaFactor:
      return tr("Ball inertia factor");
    case PhysicsSetting::kSettleDamping:
      return tr("Settle damping (1/s)");
  }
  return QString::fromLatin1(device::info(s).name);
}

void PhysicsSettingsFields::retranslate() {
  setTitle(tr("Physics bench (MuJoCo)"));
  for (const Field& f : fields_) {
    QWidget* w = f.spin != nullptr ? static_cast<QWidget*>(f.spin) : f.edit;
    if (auto* l = qobject_cast<QLabel*>(form_->labelForField(w))) {
      l->setText(settingLabel(f.info.setting));
    }
    w->setToolTip(tr("Range %1").arg(rangeText(f.info)));
  }
}

void PhysicsSettingsFields::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QGroupBox::changeEvent(event);
}

}  // namespace ballcloth::widgets
