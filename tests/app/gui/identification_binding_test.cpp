// Identification in the main window, from a real excitation session recorded on a simulated bench
// that departs from the planner's model (spin efficiency 0.6, a 78 mm): the result shows the
// identified values as the CLI prints them, "Save identified model…" writes the CLI's file, "Use
// identified model" makes the next run plan with it (its map in session.json, the spin planned
// over the efficiency) and the status bar says so, and switching back restores the nominal model.
// A session without excitation is refused with the translated reason. The Spin panel plans with
// the model in use, so a spin it shows as fitting starts and one it shows beyond the travel is the
// one Start refuses. The session picker takes several folders at once, and each is identified.
#include "app/gui/identification_binding.h"

#include <gtest/gtest.h>

#include <QAbstractItemView>
#include <QAction>
#include <QApplication>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QLabel>
#include <QListView>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QTranslator>
#include <QTreeView>
#include <iostream>
#include <memory>

#include "app/gui/app_settings.h"
#include "app/gui/control_dock.h"
#include "app/gui/identification_dialog.h"
#include "app/gui/main_window.h"
#include "app/gui/run_launcher.h"
#include "app/gui/translation.h"
#include "device/recording/session_reader.h"
#include "device/run/run_controller.h"
#include "device/run/run_plan.h"
#include "tests/app/gui/recorded_session_support.h"
#include "tests/app/gui/translation_support.h"
#include "widgets/panels/parameters_panel.h"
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
  // A 30 s excitation session on the misfit bench, recorded beside the settings.
  std::filesystem::path recordMisfitSession() const {
    return recordExcitationSession(dir.filePath(QStringLiteral("recorded")).toStdString(), 30.0,
                                   misfitBench());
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
          const HandController::RunInfo* run = window->controller().run();
          return window->controller().isRunning() && run != nullptr && !run->sessionDir.empty();
        },
        kTimeoutMs))
        << statusMessage().toStdString();
    if (!window->controller().isRunning()) return {};
    plannedSpinDegPerS = window->controller().run()->plan.plannedSpinDegPerS;
    const std::filesystem::path session = window->controller().run()->sessionDir;
    window->controller().stopRun();
    EXPECT_TRUE(QTest::qWaitFor([&] { return !window->controller().isRunning(); }, kTimeoutMs));
    return device::readSession(session);
  }
  double plannedSpinDegPerS = 0.0;
};

TEST(IdentificationBinding, AnExcitationSessionIsIdentifiedSavedAndPlansTheNextRun) {
  Fixture f;
  MainWindow& w = *f.window;
  const std::filesystem::path session = f.recordMisfitSession();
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

// The spin of docs/model.md's default, 10 deg/s at 0.5 Hz, fits on the nominal map; with the model
// identified from the misfit bench it is planned for 10 / 0.6 deg/s, which needs more than the
// travel. The panel says so, with the run's own numbers; Start refuses it as the panel said; the
// lowest f the panel offers starts; and the nominal model gives the nominal figures back.
TEST(IdentificationBinding, TheSpinPanelPlansWithTheModelInUseAndStartAgreesWithIt) {
  Fixture f;
  MainWindow& w = *f.window;
  const std::filesystem::path session = f.recordMisfitSession();
  ASSERT_FALSE(session.empty());
  ASSERT_TRUE(f.identifyAndWait({QString::fromStdString(session.string())}));
  ASSERT_NE(w.identification().service().model(), nullptr);
  const device::IdentifiedModel id = *w.identification().service().model();
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.linearMap().has_value(); }, kTimeoutMs));

  widgets::SpinPanel& panel = *w.spinPanel();
  const auto* note = panel.findChild<QLabel*>(QStringLiteral("identifiedModelNote"));
  const auto* warning = panel.findChild<QLabel*>(QStringLiteral("spinWarning"));
  ASSERT_NE(note, nullptr);
  ASSERT_NE(warning, nullptr);
  w.setMode(MainWindow::Mode::kSpin);
  panel.setTarget(10.0, 0.5);
  ASSERT_TRUE(panel.plan().ok);
  EXPECT_TRUE(panel.plan().fits);
  EXPECT_TRUE(note->isHidden());
  const double nominalPMm = panel.plan().PMm;
  const QString nominalWarning = warning->text();

  w.menus().actions().useIdentified->trigger();
  ASSERT_TRUE(w.launcher().identifiedModel());
  EXPECT_FALSE(note->isHidden());
  const QLocale l;
  EXPECT_TRUE(note->text().contains(
      QStringLiteral("planned for %1 °/s").arg(l.toString(10.0 / id.spinEfficiency, 'f', 1))))
      << note->text().toStdString();
  const model::Params params = w.controlDock()->parameters()->params();
  const device::ResolvedPlan beyond = device::resolvePlan(panel.runPlan(), id, params, 20.0);
  ASSERT_FALSE(panel.plan().fits) << "P = " << panel.plan().PMm << " mm";
  ASSERT_FALSE(beyond.ok);
  ASSERT_TRUE(beyond.travel.has_value()) << beyond.error;
  EXPECT_DOUBLE_EQ(beyond.travel->PMm, panel.plan().PMm);
  std::cout << "10 deg/s at 0.5 Hz with the identified model (k " << id.map.k
            << ", spin efficiency " << id.spinEfficiency << "): planned for "
            << panel.plan().request.omegaDegPerS << " deg/s, P = " << panel.plan().PMm
            << " mm (nominal " << nominalPMm << " mm)\n";
  EXPECT_TRUE(warning->text().contains(QStringLiteral("exceeds the travel")))
      << warning->text().toStdString();
  w.requestStart();
  // The device thread plans the run and refuses it.
  EXPECT_TRUE(QTest::qWaitFor([&] { return !w.controller().isRunning(); }, kTimeoutMs));
  EXPECT_TRUE(f.statusMessage().startsWith(QStringLiteral("Cannot start:")))
      << f.statusMessage().toStdString();

  // The f the panel offers is one the run takes.
  ASSERT_FALSE(panel.useSuggestedFButton()->isHidden());
  panel.useSuggestedFButton()->click();
  ASSERT_TRUE(panel.plan().fits);
  EXPECT_FALSE(warning->text().contains(QStringLiteral("exceeds the travel")))
      << warning->text().toStdString();
  const double fHz = panel.runPlan().fHz;
  const device::RecordedSession run = f.runSpin();
  ASSERT_TRUE(run.ok) << run.error;
  EXPECT_EQ(run.manifest.plan->plan.fHz, fHz);
  EXPECT_EQ(run.manifest.plan->plan.spinDegPerS, 10.0);
  EXPECT_DOUBLE_EQ(f.plannedSpinDegPerS, panel.plan().request.omegaDegPerS);

  // Back to the nominal model: its figures again.
  w.menus().actions().useIdentified->trigger();
  EXPECT_FALSE(w.launcher().identifiedModel());
  EXPECT_TRUE(note->isHidden());
  panel.setTarget(10.0, 0.5);
  EXPECT_TRUE(panel.plan().fits);
  EXPECT_EQ(panel.plan().PMm, nominalPMm);
  EXPECT_EQ(warning->text(), nominalWarning);
}

// Once the session picker is open: Ctrl-clicks each of `names` in its folder view, as an operator
// selects several folders, and clicks its accept button. Rejects the picker, and fails, when a
// name does not show up.
void pickInSessionPicker(const QStringList& names) {
  QTimer::singleShot(0, qApp, [names] {
    QFileDialog* picker = nullptr;
    if (!QTest::qWaitFor(
            [&] {
              picker = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
              return picker != nullptr;
            },
            kTimeoutMs)) {
      ADD_FAILURE() << "the session picker did not open";
      return;
    }
    QAbstractItemView* view = picker->findChild<QListView*>(QStringLiteral("listView"));
    auto* tree = picker->findChild<QTreeView*>(QStringLiteral("treeView"));
    if (tree != nullptr && tree->isVisible()) view = tree;
    for (const QString& name : names) {
      QModelIndex index;
      // An index that does not show up is reported below.
      (void)QTest::qWaitFor(
          [&] {
            const QModelIndex root = view->rootIndex();
            for (int r = 0; r < view->model()->rowCount(root); ++r) {
              const QModelIndex i = view->model()->index(r, 0, root);
              if (i.data().toString() == name) index = i;
            }
            return index.isValid();
          },
          kTimeoutMs);
      if (!index.isValid()) {
        ADD_FAILURE() << "the picker does not show " << name.toStdString();
        picker->reject();
        return;
      }
      view->scrollTo(index);
      QTest::mouseClick(view->viewport(), Qt::LeftButton, Qt::ControlModifier,
                        view->visualRect(index).center());
    }
    auto* buttons = picker->findChild<QDialogButtonBox*>(QStringLiteral("buttonBox"));
    QPushButton* accept = buttons ? buttons->button(QDialogButtonBox::Open) : nullptr;
    if (accept == nullptr || !accept->isEnabled()) {
      ADD_FAILURE() << "the picker's accept button is missing or disabled";
      picker->reject();
      return;
    }
    QTest::mouseClick(accept, Qt::LeftButton);
  });
}

// File > Identify from session…: three folders selected together in the picker are identified in
// one go. The dialog lists each with its outcome; the identified model is the last that succeeded
// until another is chosen in the list, and the refused one cannot be used.
TEST(IdentificationBinding, SeveralFoldersPickedTogetherAreEachIdentified) {
  Fixture f;
  MainWindow& w = *f.window;
  const QString sessions = f.dir.filePath(QStringLiteral("sessions"));
  const std::filesystem::path first =
      recordExcitationSession(sessions.toStdString(), 30.0, misfitBench());
  const std::filesystem::path orbit = recordOrbitSession(sessions.toStdString());
  device::BenchModel other = misfitBench();
  other.spinEfficiency = 0.8;
  const std::filesystem::path second = recordExcitationSession(sessions.toStdString(), 30.0, other);
  ASSERT_FALSE(first.empty());
  ASSERT_FALSE(orbit.empty());
  ASSERT_FALSE(second.empty());
  const QStringList names = {QString::fromStdString(first.filename().string()),
                             QString::fromStdString(orbit.filename().string()),
                             QString::fromStdString(second.filename().string())};
  ASSERT_EQ(names.size(), 3);
  ASSERT_NE(names[0], names[2]);

  IdentificationService& service = w.identification().service();
  pickInSessionPicker(names);
  w.menus().actions().identify->trigger();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !service.busy(); }, kTimeoutMs));
  ASSERT_EQ(service.results().size(), 3u) << f.statusMessage().toStdString();
  QStringList identified;
  for (const SessionIdentificationResult& r : service.results())
    identified << QDir(r.dir).dirName();
  identified.sort();
  QStringList expected = names;
  expected.sort();
  EXPECT_EQ(identified, expected);
  const auto resultOf =
      [&](const std::filesystem::path& dir) -> const SessionIdentificationResult* {
    for (const SessionIdentificationResult& r : service.results()) {
      if (QDir(r.dir) == QDir(QString::fromStdString(dir.string()))) return &r;
    }
    return nullptr;
  };
  ASSERT_NE(resultOf(first), nullptr);
  ASSERT_NE(resultOf(second), nullptr);
  ASSERT_NE(resultOf(orbit), nullptr);
  EXPECT_TRUE(resultOf(first)->identification.ok) << resultOf(first)->identification.error;
  EXPECT_TRUE(resultOf(second)->identification.ok) << resultOf(second)->identification.error;
  EXPECT_TRUE(resultOf(orbit)->refused());
  EXPECT_EQ(f.statusMessage(),
            QStringLiteral("Identified; 1 of the sessions could not be identified."));

  // The dialog lists all three in the service's order; the last that succeeded is the model.
  ASSERT_NE(w.identification().dialog(), nullptr);
  auto* list =
      w.identification().dialog()->findChild<QListWidget*>(QStringLiteral("identifiedSessions"));
  ASSERT_NE(list, nullptr);
  ASSERT_EQ(list->count(), 3);
  int lastOk = -1;
  int refused = -1;
  for (int i = 0; i < 3; ++i) {
    const SessionIdentificationResult& r = service.results()[static_cast<std::size_t>(i)];
    EXPECT_TRUE(list->item(i)->text().contains(QDir(r.dir).dirName()))
        << list->item(i)->text().toStdString();
    if (r.identification.ok) lastOk = i;
    if (r.refused()) refused = i;
  }
  EXPECT_EQ(service.chosen(), lastOk);
  EXPECT_EQ(list->currentRow(), lastOk);
  auto* use =
      w.identification().dialog()->findChild<QPushButton*>(QStringLiteral("useIdentifiedModel"));
  ASSERT_NE(use, nullptr);
  EXPECT_TRUE(use->isEnabled());

  // Choosing the other identified session makes it the model; the refused one cannot be used.
  int otherOk = -1;
  for (int i = 0; i < 3; ++i) {
    if (i != lastOk && service.results()[static_cast<std::size_t>(i)].identification.ok)
      otherOk = i;
  }
  ASSERT_GE(otherOk, 0);
  list->setCurrentRow(otherOk);
  EXPECT_EQ(service.chosen(), otherOk);
  EXPECT_EQ(service.model()->session,
            service.results()[static_cast<std::size_t>(otherOk)].identification.model.session);
  EXPECT_TRUE(use->isEnabled());
  list->setCurrentRow(refused);
  EXPECT_EQ(service.chosen(), otherOk);
  EXPECT_FALSE(use->isEnabled());
  EXPECT_TRUE(
      w.identification().dialog()->reportText().contains(QStringLiteral("cannot be identified")))
      << w.identification().dialog()->reportText().toStdString();
}

}  // namespace
}  // namespace ballcloth::gui
