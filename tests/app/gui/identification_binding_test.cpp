// Identification in the main window, from a real excitation session recorded on a simulated bench
// that departs from the planner's model (spin efficiency 0.6, a 78 mm): the result shows the
// identified values as the CLI prints them, "Save identified model…" writes the CLI's file, "Use
// identified model" makes the next run plan with it (its map in session.json, the spin planned
// over the efficiency) and the status bar says so, and switching back restores the nominal model.
// A session without excitation is refused with the translated reason.
#include "app/gui/identification_binding.h"

#include <gtest/gtest.h>

#include <QAction>
#include <QLabel>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTranslator>
#include <memory>

#include "app/gui/app_settings.h"
#include "app/gui/identification_dialog.h"
#include "app/gui/main_window.h"
#include "app/gui/run_launcher.h"
#include "app/gui/translation.h"
#include "tests/app/gui/translation_support.h"
#include "device/recording/session_reader.h"
#include "device/run/run_controller.h"
#include "tests/app/gui/recorded_session_support.h"
#include "widgets/panels/spin_panel.h"

namespace ballcloth::gui {
namespace {

constexpr int kTimeoutMs = 60000;

device::BenchModel misfitBench() {
  device::BenchModel b;
  b.spinEfficiency = 0.6;
  b.a = 78.0;
  b.preset = "ideal+overrides";
  return b;
}

struct Fixture {
  QTemporaryDir dir;
  AppSettings settings{dir.filePath(QStringLiteral("settings.ini"))};
  std::unique_ptr<MainWindow> window;

  Fixture() {
    GuiOptions options;
    options.simulated = true;
    options.recordDir = dir.filePath(QStringLiteral("sessions")).toStdString();
    window = std::make_unique<MainWindow>(options, settings);
    window->show();
    EXPECT_TRUE(QTest::qWaitFor([&] { return window->controller().isConnected(); }, kTimeoutMs));
  }
  ~Fixture() { window->controller().disconnectHand(); }

  QString statusMessage() const {
    return window->findChild<QLabel*>(QStringLiteral("statusMessage"))->text();
  }
  QString planningModel() const {
    return window->findChild<QLabel*>(QStringLiteral("planningModel"))->text();
  }
  bool identifyAndWait(const QStringList& dirs) {
    IdentificationBinding& b = window->identification();
    b.identifySessions(dirs);
    return QTest::qWaitFor([&] { return !b.service().busy(); }, kTimeoutMs);
  }
  // Starts a spin run, waits for its session folder, stops it and reads it back.
  device::RecordedSession runSpin() {
    window->setMode(MainWindow::Mode::kSpin);
    window->requestStart();
    EXPECT_TRUE(QTest::qWaitFor(
        [&] {
          return window->controller().isRunning() && !window->controller().run()->sessionDir().empty();
        },
        kTimeoutMs))
        << statusMessage().toStdString();
    if (!window->controller().isRunning()) return {};
    plannedSpinDegPerS = window->controller().run()->plan().plannedSpinDegPerS;
    const std::filesystem::path session = window->controller().run()->sessionDir();
    window->controller().stopRun();
    EXPECT_TRUE(QTest::qWaitFor([&] { return !window->controller().isRunning(); }, kTimeoutMs));
    return device::readSession(session);
  }
  double plannedSpinDegPerS = 0.0;
};

TEST(IdentificationBinding, AnExcitationSessionIsIdentifiedSavedAndPlansTheNextRun) {
  Fixture f;
  MainWindow& w = *f.window;
  const std::filesystem::path session =
      recordExcitationSession(f.dir.filePath(QStringLiteral("recorded")).toStdString(), 30.0,
                              misfitBench());
  ASSERT_FALSE(session.empty());
  const MainMenus::Actions& a = w.menus().actions();
  EXPECT_FALSE(a.useIdentified->isEnabled()) << "nothing identified yet";
  EXPECT_EQ(f.planningModel(), QStringLiteral("Plans with the nominal model"));

  ASSERT_TRUE(f.identifyAndWait({QString::fromStdString(session.string())}));
  IdentificationService& service = w.identification().service();
  ASSERT_EQ(service.results().size(), 1u);
  const device::SessionIdentification& id = service.results()[0].identification;
  ASSERT_TRUE(id.ok) << id.error;
  // The same numbers as `ballcloth-cli identify` on the same files.
  const device::SessionIdentification cli = device::identifySession(device::readSession(session));
  ASSERT_TRUE(cli.ok);
  EXPECT_EQ(device::toJson(id.model), device::toJson(cli.model));
  EXPECT_NEAR(id.model.spinEfficiency, 0.6, 0.1) << "the bench's spin efficiency comes back";

  ASSERT_NE(w.identification().dialog(), nullptr);
  const QString report = w.identification().dialog()->reportText();
  const QLocale l;
  EXPECT_TRUE(report.contains(QStringLiteral("k (effective): %1 ± %2")
                                  .arg(l.toString(id.model.map.k, 'f', 4),
                                       l.toString(id.model.kStdError, 'f', 4))))
      << report.toStdString();
  EXPECT_TRUE(report.contains(QStringLiteral("Spin efficiency: %1 ± %2")
                                  .arg(l.toString(id.model.spinEfficiency, 'f', 3),
                                       l.toString(id.model.spinEfficiencyStdError, 'f', 3))))
      << report.toStdString();
  EXPECT_TRUE(report.contains(QStringLiteral("Servo lag: ")));
  EXPECT_TRUE(report.contains(QStringLiteral("Residual: ")));
  EXPECT_TRUE(f.statusMessage().startsWith(QStringLiteral("Identified the model of")))
      << f.statusMessage().toStdString();

  // Saved, it is the file `identify --out` writes and `run --identified` reads.
  const QString saved = f.dir.filePath(QStringLiteral("identified.json"));
  QSignalSpy spy(&service, &IdentificationService::saved);
  service.save(saved);
  ASSERT_TRUE(spy.wait(kTimeoutMs));
  EXPECT_EQ(spy.at(0).at(1).toString(), QString());
  EXPECT_EQ(device::toJson(device::loadIdentifiedModel(saved.toStdString())), device::toJson(cli.model));

  // The nominal model plans until the operator switches. A slow spin, so that the identified
  // model's plan (the spin over the efficiency 0.6) still fits the travel at f = 0.5 Hz.
  w.spinPanel()->setTarget(5.0, 0.5);
  const device::RecordedSession nominal = f.runSpin();
  ASSERT_TRUE(nominal.ok) << nominal.error;
  const double targetDegPerS = nominal.manifest.plan->plan.spinDegPerS;
  EXPECT_DOUBLE_EQ(targetDegPerS, 5.0);
  EXPECT_NE(nominal.manifest.parameters->map.k, id.model.map.k);
  EXPECT_DOUBLE_EQ(f.plannedSpinDegPerS, targetDegPerS);

  ASSERT_TRUE(a.useIdentified->isEnabled());
  a.useIdentified->trigger();
  EXPECT_TRUE(a.useIdentified->isChecked());
  ASSERT_TRUE(w.launcher().identifiedModel());
  EXPECT_TRUE(f.planningModel().startsWith(QStringLiteral("Plans with the identified model")))
      << f.planningModel().toStdString();
  const device::RecordedSession identified = f.runSpin();
  ASSERT_TRUE(identified.ok) << identified.error;
  EXPECT_DOUBLE_EQ(identified.manifest.parameters->map.k, id.model.map.k);
  EXPECT_TRUE(identified.manifest.parameters->map.B.isApprox(id.model.map.B, 1e-12));
  EXPECT_NEAR(f.plannedSpinDegPerS, targetDegPerS / id.model.spinEfficiency, 1e-9);

  // And back to the nominal model.
  a.useIdentified->trigger();
  EXPECT_FALSE(w.launcher().identifiedModel());
  EXPECT_EQ(f.planningModel(), QStringLiteral("Plans with the nominal model"));
  const device::RecordedSession back = f.runSpin();
  ASSERT_TRUE(back.ok) << back.error;
  EXPECT_DOUBLE_EQ(back.manifest.parameters->map.k, nominal.manifest.parameters->map.k);
}

TEST(IdentificationBinding, ASessionWithoutExcitationIsRefusedWithTheTranslatedReason) {
  Fixture f;
  QTemporaryDir recorded;
  const std::filesystem::path orbit = recordOrbitSession(recorded.path().toStdString());
  ASSERT_FALSE(orbit.empty());
  ASSERT_TRUE(f.identifyAndWait({QString::fromStdString(orbit.string())}));
  IdentificationService& service = f.window->identification().service();
  ASSERT_EQ(service.results().size(), 1u);
  EXPECT_TRUE(service.results()[0].refused()) << service.results()[0].identification.error;
  EXPECT_EQ(service.model(), nullptr);
  const MainMenus::Actions& a = f.window->menus().actions();
  EXPECT_FALSE(a.useIdentified->isEnabled());
  EXPECT_FALSE(a.saveIdentified->isEnabled());
  const QString english = f.window->identification().dialog()->reportText();
  EXPECT_TRUE(english.contains(QStringLiteral("cannot be identified"))) << english.toStdString();
  EXPECT_TRUE(english.contains(QStringLiteral("too short"))) << english.toStdString();
  EXPECT_EQ(f.statusMessage(), english);

  QString error;
  ASSERT_EQ(installTranslation(*qApp, QStringLiteral("ja"), &error), QStringLiteral("ja"));
  ASSERT_TRUE(f.identifyAndWait({QString::fromStdString(orbit.string())}));
  const QString japanese = f.window->identification().dialog()->reportText();
  const QString planning = f.planningModel();
  removeTranslations();
  EXPECT_TRUE(japanese.contains(QStringLiteral("同定できません"))) << japanese.toStdString();
  EXPECT_TRUE(japanese.contains(QStringLiteral("短すぎます"))) << japanese.toStdString();
  EXPECT_TRUE(planning.contains(QStringLiteral("公称モデル"))) << planning.toStdString();
}

}  // namespace
}  // namespace ballcloth::gui
