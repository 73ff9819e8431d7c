// The physics bench's settings (device/simulation/physics_settings.h) as fields, one per row of
// physicsSettingInfos() with its unit and range: a spin box for a whole-number setting (it cannot
// leave its range), a text field for the others. A value out of range or not a number stays as
// typed; error() names the setting in the UI's language (from PhysicsSettingsProblem) and
// settings() keeps the last good value of a field that is not a number.
#pragma once

#include <QGroupBox>
#include <QString>
#include <vector>

#include "device/simulation/physics_settings.h"

class QFormLayout;
class QLineEdit;
class QSpinBox;

namespace ballcloth::widgets {

class PhysicsSettingsFields : public QGroupBox {
  Q_OBJECT

 public:
  explicit PhysicsSettingsFields(QWidget* parent = nullptr);

  device::PhysicsSettings settings() const;
  void setSettings(const device::PhysicsSettings& s);
  // The first field that is not a number, else the first setting out of range; empty when good.
  QString error() const;

  // The setting's name with its unit, in the UI's language: "Timestep (s)".
  static QString settingLabel(device::PhysicsSetting s);

 signals:
  void edited();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  struct Field {
    device::PhysicsSettingInfo info;
    QLineEdit* edit = nullptr;  // a real-valued setting
    QSpinBox* spin = nullptr;   // a whole-number one
  };

  QString rangeText(const device::PhysicsSettingInfo& info) const;
  void retranslate();

  QFormLayout* form_ = nullptr;
  std::vector<Field> fields_;
  device::PhysicsSettings shown_;  // what setSettings() showed, for fields that are not numbers
};

}  // namespace ballcloth::widgets
