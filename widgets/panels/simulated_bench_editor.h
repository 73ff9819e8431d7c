// The simulated hand's bench model (device/simulation/bench_model.h, docs/model.md section 10): a
// preset choice (ideal, paper, custom) and a field per ingredient with its unit. Choosing ideal or
// paper fills the fields; editing a field makes the choice "custom" (the bench model's
// "<preset>+overrides"). Each field is range-checked as it is typed, and error() names the first
// bad one in the current language; a bad value is never clamped or dropped, it stays in its field
// for the operator to correct. The "paper" preset is a calibrated model tuned to reproduce the
// paper's measured losses, not data, and the editor says so. The "physics" preset (MuJoCo's ball on
// a lattice cloth) is a model too and says so; it shows its own settings (PhysicsSettingsFields)
// and disables the spin and roll efficiencies, which emerge from the contact there.
#pragma once

#include <QString>
#include <QWidget>
#include <vector>

#include "device/simulation/bench_model.h"

class QComboBox;
class QFormLayout;
class QLabel;
class QLineEdit;

namespace ballcloth::widgets {
class PhysicsSettingsFields;
}

namespace ballcloth::widgets {

class SimulatedBenchEditor : public QWidget {
  Q_OBJECT

 public:
  explicit SimulatedBenchEditor(QWidget* parent = nullptr);

  // What the fields say; meaningful only while error() is empty (otherwise the last good model).
  device::BenchModel bench() const;
  // Shows b: its preset, or "custom" for "<preset>+overrides", and every value.
  void setBench(const device::BenchModel& b);
  // Names the first field whose text is not a number in its range; empty when all are good.
  QString error() const;

  // "ideal", "paper", "physics" or "custom".
  QString presetChoice() const;
  // The bench moves the ball by physics (the physics preset, or custom values from it): its
  // settings' fields show, the spin and roll efficiencies are disabled (they emerge there).
  bool physicsPlant() const;

 signals:
  void benchChanged();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  // One ingredient's field. `optional` fields may be left empty (the planner's value).
  struct Field {
    QLineEdit* edit = nullptr;
    double min = 0.0;
    double max = 0.0;
    bool minOpen = false;  // min itself is out of range
    bool optional = false;
  };

  QLineEdit* addField(const char* name, double min, double max, bool minOpen,
                      bool optional = false);
  void choosePreset(int index);
  void fieldEdited();
  void showValues(const device::BenchModel& b);
  QString fieldLabel(const QLineEdit* edit) const;
  QString rangeText(const Field& f) const;
  QString fieldError(const Field& f) const;
  void retranslate();

  QComboBox* preset_ = nullptr;
  QLabel* note_ = nullptr;
  QLabel* error_ = nullptr;
  QFormLayout* form_ = nullptr;
  std::vector<Field> fields_;
  QLineEdit* spin_ = nullptr;
  QLineEdit* roll_ = nullptr;
  QLineEdit* a_ = nullptr;
  QLineEdit* A_ = nullptr;
  QLineEdit* R_ = nullptr;
  QLineEdit* lag_ = nullptr;
  QLineEdit* backlash_ = nullptr;
  QLineEdit* noise_ = nullptr;
  QLineEdit* biasX_ = nullptr;
  QLineEdit* biasY_ = nullptr;
  QLineEdit* biasZ_ = nullptr;
  QLineEdit* accNoise_ = nullptr;
  QLineEdit* imuRate_ = nullptr;
  PhysicsSettingsFields* physics_ = nullptr;
  device::BenchModel base_;  // the preset the fields started from
};

}  // namespace ballcloth::widgets
