// The simulated-bench editor: a preset fills every field, editing a field makes the choice
// "custom" with the bench model's "+overrides", a bad value is refused with a message naming the
// field and stays as typed, a model round-trips through setBench(), the physics preset shows its
// own settings and disables the efficiencies that emerge there, and every text goes through
// the translator (the real Japanese is checked in tests/app/gui/simulated_bench_settings_test.cpp).
#include "widgets/panels/simulated_bench_editor.h"

#include <gtest/gtest.h>

#include <QComboBox>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QTest>

#include "tests/widgets/common/scoped_translator_support.h"
#include "widgets/panels/connection_panel.h"

namespace ballcloth::widgets {
namespace {

QLineEdit* field(const SimulatedBenchEditor& e, const char* name) {
  auto* f = e.findChild<QLineEdit*>(QString::fromLatin1(name));
  EXPECT_NE(f, nullptr) << name;
  return f;
}

// Types text into the field as a person would (textEdited fires, unlike setText()).
void retype(QLineEdit* f, const QString& text) {
  f->selectAll();
  QTest::keyClick(f, Qt::Key_Delete);
  QTest::keyClicks(f, text);
}

void choose(SimulatedBenchEditor& e, const char* preset) {
  auto* box = e.findChild<QComboBox*>(QStringLiteral("benchPreset"));
  ASSERT_NE(box, nullptr);
  const int index = box->findData(QString::fromLatin1(preset));
  ASSERT_GE(index, 0) << preset;
  box->setCurrentIndex(index);
  emit box->activated(index);  // what a person's choice emits
}

TEST(SimulatedBenchEditor, StartsIdealAndThePaperPresetFillsEveryField) {
  SimulatedBenchEditor editor;
  EXPECT_EQ(editor.presetChoice(), QStringLiteral("ideal"));
  EXPECT_EQ(editor.bench(), device::BenchModel{});
  EXPECT_EQ(field(editor, "benchSpinEfficiency")->text(), QStringLiteral("1"));
  EXPECT_TRUE(field(editor, "benchA")->text().isEmpty()) << "the planner's a";

  choose(editor, "paper");
  EXPECT_EQ(editor.presetChoice(), QStringLiteral("paper"));
  const device::BenchModel paper = *device::benchPreset("paper");
  EXPECT_EQ(editor.bench(), paper);
  EXPECT_EQ(field(editor, "benchSpinEfficiency")->text().toDouble(), paper.spinEfficiency);
  EXPECT_EQ(field(editor, "benchRollEfficiency")->text().toDouble(), paper.rollEfficiency);
  EXPECT_EQ(field(editor, "benchServoLag")->text().toDouble(), paper.servoLagS);
  EXPECT_EQ(field(editor, "benchBacklash")->text().toDouble(), paper.backlashMm);
  EXPECT_EQ(field(editor, "benchGyroNoise")->text().toDouble(), paper.gyroNoiseDps);
  EXPECT_EQ(field(editor, "benchImuRate")->text().toDouble(), paper.imuRateHz);
  auto* note = editor.findChild<QLabel*>(QStringLiteral("benchPresetNote"));
  ASSERT_NE(note, nullptr);
  EXPECT_TRUE(note->text().contains(QStringLiteral("calibrated model"))) << note->text().toStdString();
  EXPECT_TRUE(note->text().contains(QStringLiteral("not data"))) << note->text().toStdString();

  choose(editor, "ideal");
  EXPECT_EQ(editor.bench(), device::BenchModel{});
  EXPECT_EQ(field(editor, "benchSpinEfficiency")->text(), QStringLiteral("1"));
}

TEST(SimulatedBenchEditor, EditingAFieldMakesTheBenchCustom) {
  SimulatedBenchEditor editor;
  choose(editor, "paper");
  int changes = 0;
  QObject::connect(&editor, &SimulatedBenchEditor::benchChanged, [&] { ++changes; });
  retype(field(editor, "benchSpinEfficiency"), QStringLiteral("0.7"));
  retype(field(editor, "benchA"), QStringLiteral("78"));
  EXPECT_GT(changes, 0);
  EXPECT_EQ(editor.presetChoice(), QStringLiteral("custom"));
  EXPECT_TRUE(editor.error().isEmpty()) << editor.error().toStdString();
  const device::BenchModel b = editor.bench();
  EXPECT_EQ(b.preset, "paper+overrides");
  EXPECT_DOUBLE_EQ(b.spinEfficiency, 0.7);
  EXPECT_EQ(b.a, std::optional<double>(78.0));
  EXPECT_DOUBLE_EQ(b.servoLagS, device::benchPreset("paper")->servoLagS) << "the rest stays paper";
  EXPECT_EQ(device::validate(b), std::nullopt);
}

TEST(SimulatedBenchEditor, ABadValueIsRefusedNamingTheFieldAndKeptAsTyped) {
  SimulatedBenchEditor editor;
  auto* spin = field(editor, "benchSpinEfficiency");
  retype(spin, QStringLiteral("1.5"));
  EXPECT_TRUE(editor.error().contains(QStringLiteral("Spin efficiency"))) << editor.error().toStdString();
  EXPECT_TRUE(editor.error().contains(QStringLiteral("(0, 1]"))) << editor.error().toStdString();
  EXPECT_EQ(spin->text(), QStringLiteral("1.5")) << "nothing is clamped or lost";
  auto* shown = editor.findChild<QLabel*>(QStringLiteral("benchError"));
  ASSERT_NE(shown, nullptr);
  EXPECT_EQ(shown->text(), editor.error());

  retype(spin, QStringLiteral("0.5"));
  EXPECT_TRUE(editor.error().isEmpty());
  retype(field(editor, "benchServoLag"), QStringLiteral("fast"));
  EXPECT_TRUE(editor.error().contains(QStringLiteral("Servo lag (s)"))) << editor.error().toStdString();
  EXPECT_TRUE(editor.error().contains(QStringLiteral("fast")));
  retype(field(editor, "benchServoLag"), QStringLiteral("0"));
  retype(field(editor, "benchGyroBiasY"), QStringLiteral("-150"));
  EXPECT_TRUE(editor.error().contains(QStringLiteral("Gyro bias Y"))) << editor.error().toStdString();
  retype(field(editor, "benchGyroBiasY"), QStringLiteral("0"));
  retype(field(editor, "benchAccNoise"), QStringLiteral("1.5"));
  EXPECT_TRUE(editor.error().contains(QStringLiteral("Accelerometer noise (g)")))
      << editor.error().toStdString();
  EXPECT_TRUE(editor.error().contains(QStringLiteral("[0, 1]"))) << editor.error().toStdString();
  retype(field(editor, "benchAccNoise"), QStringLiteral("0.004"));
  EXPECT_TRUE(editor.error().isEmpty()) << editor.error().toStdString();
  EXPECT_DOUBLE_EQ(editor.bench().accNoiseG, 0.004);
  retype(field(editor, "benchImuRate"), QStringLiteral("0"));
  EXPECT_TRUE(editor.error().contains(QStringLiteral("IMU rate"))) << editor.error().toStdString();
}

TEST(SimulatedBenchEditor, TheConnectionPanelDoesNotConnectABadBench) {
  ConnectionPanel panel;
  int requests = 0;
  QObject::connect(&panel, &ConnectionPanel::connectRequested, [&] { ++requests; });
  retype(field(*panel.benchEditor(), "benchBacklash"), QStringLiteral("9"));
  auto* button = panel.findChild<QWidget*>(QStringLiteral("connectButton"));
  ASSERT_NE(button, nullptr);
  QTest::mouseClick(button, Qt::LeftButton);
  EXPECT_EQ(requests, 0);
  bool named = false;
  for (auto* l : panel.findChildren<QLabel*>()) {
    named = named || (l->text().contains(QStringLiteral("Backlash (mm)")) && l->text().contains(QStringLiteral("9")));
  }
  EXPECT_TRUE(named) << "the panel says which field is wrong";
  retype(field(*panel.benchEditor(), "benchBacklash"), QStringLiteral("0.1"));
  QTest::mouseClick(button, Qt::LeftButton);
  EXPECT_EQ(requests, 1);
  EXPECT_DOUBLE_EQ(panel.choice().bench.backlashMm, 0.1);
}

TEST(SimulatedBenchEditor, SetBenchShowsAPresetOrCustomModel) {
  SimulatedBenchEditor editor;
  device::BenchModel b = *device::benchPreset("paper");
  b.gyroBiasDps = {0.5, -0.25, 2.0};
  b.accNoiseG = 0.002;
  b.R = 31.0;
  b.preset = "paper+overrides";
  editor.setBench(b);
  EXPECT_EQ(editor.presetChoice(), QStringLiteral("custom"));
  EXPECT_EQ(editor.bench(), b);
  editor.setBench(*device::benchPreset("paper"));
  EXPECT_EQ(editor.presetChoice(), QStringLiteral("paper"));
  EXPECT_EQ(editor.bench(), *device::benchPreset("paper"));
}

// The physics preset shows a field per physics setting (whole numbers in spin boxes with the
// table's range), disables the spin and roll efficiencies with the reason, keeps servo lag,
// backlash and the IMU editable, says it is a model, and returns the physics settings it shows.
TEST(SimulatedBenchEditor, ThePhysicsPresetShowsItsSettingsAndDisablesTheEfficiencies) {
  SimulatedBenchEditor editor;
  auto* group = editor.findChild<QGroupBox*>(QStringLiteral("physicsSettings"));
  ASSERT_NE(group, nullptr);
  EXPECT_TRUE(group->isHidden()) << "no physics fields on the ideal bench";
  EXPECT_FALSE(editor.physicsPlant());

  choose(editor, "physics");
  EXPECT_EQ(editor.presetChoice(), QStringLiteral("physics"));
  EXPECT_TRUE(editor.physicsPlant());
  EXPECT_FALSE(group->isHidden());
  const device::BenchModel physics = *device::benchPreset("physics");
  EXPECT_EQ(editor.bench(), physics);
  EXPECT_EQ(editor.bench().plant, device::PlantKind::kPhysics);
  EXPECT_TRUE(editor.error().isEmpty()) << editor.error().toStdString();

  for (const device::PhysicsSettingInfo& info : device::physicsSettingInfos()) {
    const QString name = QStringLiteral("physics_") + QString::fromLatin1(info.key);
    if (info.integer) {
      auto* spin = group->findChild<QSpinBox*>(name);
      ASSERT_NE(spin, nullptr) << info.key;
      EXPECT_EQ(spin->minimum(), info.min) << info.key;
      EXPECT_EQ(spin->maximum(), info.max) << info.key;
      EXPECT_EQ(spin->value(), device::value(physics.physics, info.setting)) << info.key;
    } else {
      auto* edit = group->findChild<QLineEdit*>(name);
      ASSERT_NE(edit, nullptr) << info.key;
      EXPECT_EQ(edit->text().toDouble(), device::value(physics.physics, info.setting)) << info.key;
    }
  }
  bool unitShown = false;
  for (auto* l : group->findChildren<QLabel*>())
    unitShown = unitShown || l->text() == QStringLiteral("Timestep (s)");
  EXPECT_TRUE(unitShown) << "the timestep's label gives its unit";

  for (const char* name : {"benchSpinEfficiency", "benchRollEfficiency"}) {
    EXPECT_FALSE(field(editor, name)->isEnabled()) << name;
    EXPECT_TRUE(field(editor, name)->toolTip().contains(QStringLiteral("emerge"))) << name;
  }
  for (const char* name : {"benchServoLag", "benchBacklash", "benchGyroNoise", "benchImuRate"}) {
    EXPECT_TRUE(field(editor, name)->isEnabled()) << name;
  }
  auto* note = editor.findChild<QLabel*>(QStringLiteral("benchPresetNote"));
  EXPECT_TRUE(note->text().contains(QStringLiteral("a model, not data")))
      << note->text().toStdString();

  choose(editor, "ideal");
  EXPECT_TRUE(group->isHidden());
  EXPECT_TRUE(field(editor, "benchSpinEfficiency")->isEnabled());
  EXPECT_EQ(editor.bench(), device::BenchModel{});
}

// Edits of the physics fields, the servos and the IMU make a custom physics bench that carries
// them, valid as the device layer checks it.
TEST(SimulatedBenchEditor, ACustomPhysicsBenchCarriesItsSettings) {
  SimulatedBenchEditor editor;
  choose(editor, "physics");
  retype(field(editor, "physics_timestep_s"), QStringLiteral("0.0005"));
  retype(field(editor, "physics_sliding_friction"), QStringLiteral("0.3"));
  auto* divisions = editor.findChild<QSpinBox*>(QStringLiteral("physics_lattice_divisions"));
  ASSERT_NE(divisions, nullptr);
  divisions->setValue(8);
  retype(field(editor, "benchServoLag"), QStringLiteral("0.02"));
  retype(field(editor, "benchGyroNoise"), QStringLiteral("0.5"));
  EXPECT_EQ(editor.presetChoice(), QStringLiteral("custom"));
  EXPECT_TRUE(editor.physicsPlant()) << "custom values from the physics preset stay physics";
  EXPECT_TRUE(editor.error().isEmpty()) << editor.error().toStdString();
  const device::BenchModel b = editor.bench();
  EXPECT_EQ(b.preset, "physics+overrides");
  EXPECT_EQ(b.plant, device::PlantKind::kPhysics);
  EXPECT_DOUBLE_EQ(b.physics.timestepS, 0.0005);
  EXPECT_DOUBLE_EQ(b.physics.slidingFriction, 0.3);
  EXPECT_EQ(b.physics.latticeDivisions, 8);
  EXPECT_DOUBLE_EQ(b.physics.torsionalFrictionMm, device::PhysicsSettings{}.torsionalFrictionMm);
  EXPECT_DOUBLE_EQ(b.servoLagS, 0.02);
  EXPECT_DOUBLE_EQ(b.gyroNoiseDps, 0.5);
  EXPECT_DOUBLE_EQ(b.spinEfficiency, 1.0);
  EXPECT_EQ(device::validate(b), std::nullopt);

  // What it returns it shows again.
  SimulatedBenchEditor again;
  again.setBench(b);
  EXPECT_EQ(again.presetChoice(), QStringLiteral("custom"));
  EXPECT_TRUE(again.physicsPlant());
  EXPECT_EQ(again.bench(), b);
  EXPECT_EQ(again.findChild<QSpinBox*>(QStringLiteral("physics_lattice_divisions"))->value(), 8);
}

// A physics setting out of range or not a number is refused naming the setting (through
// PhysicsSettingsProblem), stays as typed, and the connection panel does not connect it.
TEST(SimulatedBenchEditor, ABadPhysicsSettingIsRefusedNamingIt) {
  ConnectionPanel panel;
  SimulatedBenchEditor& editor = *panel.benchEditor();
  int requests = 0;
  QObject::connect(&panel, &ConnectionPanel::connectRequested, [&] { ++requests; });
  choose(editor, "physics");
  auto* timestep = field(editor, "physics_timestep_s");
  retype(timestep, QStringLiteral("0.1"));
  const QString e = editor.error();
  EXPECT_TRUE(e.contains(QStringLiteral("Timestep (s)"))) << e.toStdString();
  EXPECT_TRUE(e.contains(QStringLiteral("0.1"))) << e.toStdString();
  EXPECT_TRUE(e.contains(QStringLiteral("[5e-05, 0.002]"))) << e.toStdString();
  EXPECT_EQ(timestep->text(), QStringLiteral("0.1")) << "nothing is clamped or lost";
  EXPECT_EQ(editor.findChild<QLabel*>(QStringLiteral("benchError"))->text(), e);
  auto* button = panel.findChild<QWidget*>(QStringLiteral("connectButton"));
  ASSERT_NE(button, nullptr);
  QTest::mouseClick(button, Qt::LeftButton);
  EXPECT_EQ(requests, 0);

  retype(timestep, QStringLiteral("0.001"));
  EXPECT_TRUE(editor.error().isEmpty()) << editor.error().toStdString();
  retype(field(editor, "physics_constraint_impedance"), QStringLiteral("1"));
  EXPECT_TRUE(editor.error().contains(QStringLiteral("Constraint impedance")))
      << editor.error().toStdString();
  retype(field(editor, "physics_constraint_impedance"), QStringLiteral("0.995"));
  retype(field(editor, "physics_sliding_friction"), QStringLiteral("grippy"));
  EXPECT_TRUE(editor.error().contains(QStringLiteral("Sliding friction")))
      << editor.error().toStdString();
  EXPECT_TRUE(editor.error().contains(QStringLiteral("grippy")));
  retype(field(editor, "physics_sliding_friction"), QStringLiteral("0.24"));
  EXPECT_TRUE(editor.error().isEmpty()) << editor.error().toStdString();
  QTest::mouseClick(button, Qt::LeftButton);
  EXPECT_EQ(requests, 1);
  EXPECT_EQ(panel.choice().bench.plant, device::PlantKind::kPhysics);
}

// Every text comes through tr() in the editor's own context.
class MarkingTranslator : public QTranslator {
 public:
  QString translate(const char* context, const char* source, const char* = nullptr,
                    int = -1) const override {
    if (QByteArrayView(context) != "ballcloth::widgets::SimulatedBenchEditor" &&
        QByteArrayView(context) != "ballcloth::widgets::PhysicsSettingsFields") {
      return {};
    }
    return QStringLiteral("訳") + QString::fromUtf8(source);
  }
  bool isEmpty() const override { return false; }
};

TEST(SimulatedBenchEditor, EveryTextIsTranslated) {
  ScopedTranslator<MarkingTranslator> ja;
  SimulatedBenchEditor editor;
  choose(editor, "physics");
  retype(field(editor, "physics_timestep_s"), QStringLiteral("1"));
  EXPECT_TRUE(editor.error().startsWith(QStringLiteral("訳"))) << editor.error().toStdString();
  EXPECT_TRUE(editor.findChild<QGroupBox*>(QStringLiteral("physicsSettings"))
                  ->title()
                  .startsWith(QStringLiteral("訳")));
  choose(editor, "paper");
  retype(field(editor, "benchRollEfficiency"), QStringLiteral("2"));
  EXPECT_TRUE(editor.error().startsWith(QStringLiteral("訳"))) << editor.error().toStdString();
  for (auto* l : editor.findChildren<QLabel*>()) {
    if (!l->text().isEmpty()) {
      EXPECT_TRUE(l->text().startsWith(QStringLiteral("訳"))) << l->text().toStdString();
    }
  }
  auto* box = editor.findChild<QComboBox*>(QStringLiteral("benchPreset"));
  for (int i = 0; i < box->count(); ++i) {
    EXPECT_TRUE(box->itemText(i).startsWith(QStringLiteral("訳"))) << box->itemText(i).toStdString();
  }
}

}  // namespace
}  // namespace ballcloth::widgets
