// Under the Japanese translation, no English may be left in the main window: every text a person
// can see (labels, buttons, tabs, group boxes, docks, the status bar, the window title, the menus
// and their actions, tooltips) is walked, on the simulated hand and on a replay, and each ASCII
// word of three letters or more must be on the explicit allow-list below (units, symbols of the
// model, names) or inside a path. Device and model strings shown in the GUI are the usual leak:
// the GUI must word them itself (widgets/common/device_text.h, model_text.h).
#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QAbstractSpinBox>
#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSet>
#include <QStatusBar>
#include <QTabBar>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTextDocumentFragment>
#include <QTranslator>
#include <memory>

#include "app/gui/app_settings.h"
#include "app/gui/control_dock.h"
#include "app/gui/main_window.h"
#include "app/gui/run_launcher.h"
#include "app/gui/translation.h"
#include "device/hand/simulated_hand.h"
#include "device/run/run_controller.h"
#include "model/linear_map.h"
#include "tests/app/gui/recorded_session_support.h"
#include "widgets/common/device_text.h"
#include "widgets/common/run_summary_text.h"
#include "widgets/panels/spin_panel.h"
#include "widgets/panels/sweep_panel.h"

namespace ballcloth::gui {
namespace {

// ASCII words that Japanese text keeps as they are: units, the model's symbols, names.
const QSet<QString> kAllowed = {
    // units
    QStringLiteral("mm"), QStringLiteral("Hz"), QStringLiteral("deg"), QStringLiteral("dps"),
    QStringLiteral("rad"), QStringLiteral("ms"), QStringLiteral("fps"), QStringLiteral("baud"),
    // hardware and formats
    QStringLiteral("IMU"), QStringLiteral("USB"), QStringLiteral("CSV"), QStringLiteral("PNG"),
    QStringLiteral("JSON"), QStringLiteral("REC"), QStringLiteral("Esc"), QStringLiteral("Ctrl"),
    QStringLiteral("Shift"), QStringLiteral("Space"), QStringLiteral("Page"),
    QStringLiteral("Dynamixel"), QStringLiteral("WitMotion"), QStringLiteral("XM430"),
    QStringLiteral("VTK"), QStringLiteral("Lissajous"), QStringLiteral("RMSE"),
    QStringLiteral("MuJoCo"),
    // the model's symbols (docs/model.md)
    QStringLiteral("Xc"), QStringLiteral("Xce"), QStringLiteral("Xcr"), QStringLiteral("Yce"),
    QStringLiteral("Ycr"), QStringLiteral("Xck"), QStringLiteral("Xcf"), QStringLiteral("zG"),
    QStringLiteral("eta"), QStringLiteral("kappa"), QStringLiteral("phi"), QStringLiteral("gamma"),
    // names (ballcloth-cli reads as "ballcloth" and "cli")
    QStringLiteral("ballcloth"), QStringLiteral("cli")};

// Paths, file names and numbers say nothing in any language: taken out before the words are read.
const QRegularExpression kPathOrFile(QStringLiteral(R"((\S*/\S*)|(\S+\.(json|csv|png|ini)\b))"));
const QRegularExpression kWord(QStringLiteral("[A-Za-z]{3,}"));

QString plain(const QString& text) {
  return Qt::mightBeRichText(text) ? QTextDocumentFragment::fromHtml(text).toPlainText() : text;
}

struct Finding {
  QString where;
  QString text;
};

class Walker {
 public:
  void add(const QString& where, const QString& text) {
    QString t = plain(text);
    t.remove(QLatin1Char('&'));  // mnemonics
    t.replace(kPathOrFile, QStringLiteral(" "));
    for (auto it = kWord.globalMatch(t); it.hasNext();) {
      const QString word = it.next().captured();
      if (!kAllowed.contains(word)) {
        findings_.push_back({where + QStringLiteral(": \"") + word + QStringLiteral("\""), text});
      }
    }
    ++texts_;
  }

  void addActions(const QString& where, const QList<QAction*>& actions) {
    for (QAction* a : actions) {
      if (a->isSeparator()) continue;
      add(where + QStringLiteral(" action"), a->text());
      if (a->toolTip() != a->text()) add(where + QStringLiteral(" action tooltip"), a->toolTip());
      if (QMenu* m = a->menu()) addActions(where + QStringLiteral(" > ") + a->text(), m->actions());
    }
  }

  void walk(QWidget* window) {
    add(QStringLiteral("window title"), window->windowTitle());
    if (auto* main = qobject_cast<QMainWindow*>(window)) {
      addActions(QStringLiteral("menu"), main->menuBar()->actions());
      add(QStringLiteral("status bar"), main->statusBar()->currentMessage());
    }
    for (QWidget* w : window->findChildren<QWidget*>()) {
      if (!w->isVisibleTo(window)) continue;
      const QString name =
          QString::fromLatin1(w->metaObject()->className()) + QLatin1Char(' ') + w->objectName();
      if (!w->toolTip().isEmpty()) add(name + QStringLiteral(" tooltip"), w->toolTip());
      if (auto* l = qobject_cast<QLabel*>(w)) add(name, l->text());
      if (auto* b = qobject_cast<QAbstractButton*>(w)) add(name, b->text());
      if (auto* g = qobject_cast<QGroupBox*>(w)) add(name, g->title());
      if (auto* d = qobject_cast<QDockWidget*>(w)) add(name, d->windowTitle());
      if (auto* s = qobject_cast<QAbstractSpinBox*>(w)) add(name, s->text());
      if (auto* c = qobject_cast<QComboBox*>(w)) {
        for (int i = 0; i < c->count(); ++i) add(name + QStringLiteral(" item"), c->itemText(i));
      }
      if (auto* e = qobject_cast<QLineEdit*>(w)) add(name, e->placeholderText());
      if (auto* t = qobject_cast<QTabBar*>(w)) {
        for (int i = 0; i < t->count(); ++i) {
          add(name + QStringLiteral(" tab"), t->tabText(i));
          add(name + QStringLiteral(" tab tooltip"), t->tabToolTip(i));
        }
      }
      if (!qobject_cast<QMenu*>(w)) addActions(name, w->actions());
    }
  }

  int texts() const { return texts_; }
  std::string report() const {
    std::string out;
    for (const Finding& f : findings_) {
      out += "  " + f.where.toStdString() + " in \"" + f.text.toStdString() + "\"\n";
    }
    return out;
  }
  bool clean() const { return findings_.empty(); }

 private:
  std::vector<Finding> findings_;
  int texts_ = 0;
};

class JapaneseText : public ::testing::Test {
 protected:
  void SetUp() override {
    QString error;
    ASSERT_EQ(installTranslation(*qApp, QStringLiteral("ja"), &error), QStringLiteral("ja"))
        << error.toStdString();
    settings_ = std::make_unique<AppSettings>(dir_.filePath(QStringLiteral("settings.ini")));
  }
  void TearDown() override {
    window_.reset();
    for (QTranslator* t : qApp->findChildren<QTranslator*>()) {
      QCoreApplication::removeTranslator(t);
      delete t;
    }
  }

  MainWindow& open(GuiOptions options) {
    options.recordDir = dir_.filePath(QStringLiteral("sessions")).toStdString();
    window_ = std::make_unique<MainWindow>(options, *settings_);
    window_->resize(1280, 800);
    window_->show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    EXPECT_TRUE(QTest::qWaitFor([&] { return window_->controller().isConnected(); }, 20000));
    // The fit of the linear map and the first samples fill the panels and the status bar.
    EXPECT_TRUE(QTest::qWaitFor([&] { return window_->linearMap().has_value(); }, 20000));
    QTest::qWait(300);
    return *window_;
  }

  void expectNoEnglish(MainWindow& w) {
    Walker walker;
    walker.walk(&w);
    EXPECT_GT(walker.texts(), 50) << "the walk saw too little to mean anything";
    EXPECT_TRUE(walker.clean()) << "English left under --lang ja:\n" << walker.report();
  }

  QTemporaryDir dir_;
  std::unique_ptr<AppSettings> settings_;
  std::unique_ptr<MainWindow> window_;
};

TEST_F(JapaneseText, TheMainWindowOnTheSimulatedHandHasNoEnglish) {
  GuiOptions options;
  options.simulated = true;
  MainWindow& w = open(options);
  for (MainWindow::Mode mode :
       {MainWindow::Mode::kManual, MainWindow::Mode::kSpin, MainWindow::Mode::kOrbit}) {
    w.setMode(mode);
    QTest::qWait(200);
    SCOPED_TRACE(static_cast<int>(mode));
    expectNoEnglish(w);
  }
}

// With an identified model in use the Spin panel says, in Japanese, that it plans with it and what
// the target becomes, also when the compensated spin needs more than the travel.
TEST_F(JapaneseText, TheSpinPanelPlanningWithAnIdentifiedModelHasNoEnglish) {
  GuiOptions options;
  options.simulated = true;
  MainWindow& w = open(options);
  w.setMode(MainWindow::Mode::kSpin);
  device::IdentifiedModel id;
  id.map = {0.70, model::idealB()};
  id.kModel = 0.72;
  id.spinEfficiency = 0.6;
  id.lagS = 0.04;
  id.session = "excite";
  w.launcher().setIdentifiedModel(id);
  auto* note = w.spinPanel()->findChild<QLabel*>(QStringLiteral("identifiedModelNote"));
  ASSERT_NE(note, nullptr);
  for (double degPerS : {5.0, 10.0}) {
    w.spinPanel()->setTarget(degPerS, 0.5);
    QTest::qWait(100);
    SCOPED_TRACE(degPerS);
    EXPECT_FALSE(note->isHidden());
    EXPECT_TRUE(note->text().contains(QStringLiteral("同定モデル"))) << note->text().toStdString();
    EXPECT_TRUE(note->text().contains(QStringLiteral("スピン効率 0.600")))
        << note->text().toStdString();
    expectNoEnglish(w);
  }
  EXPECT_FALSE(w.spinPanel()->plan().fits) << "10 deg/s over 0.6 on k 0.70 needs more than 20 mm";
  w.launcher().setIdentifiedModel(std::nullopt);
}

// The run summary of both feedback loops, in each of their states, is all Japanese but for the
// units and the model's symbols; the numbers are the summary's.
TEST_F(JapaneseText, TheFeedbackRunSummaryHasNoEnglish) {
  device::RunPlan spin;
  spin.kind = device::PlanKind::kSpin;
  spin.spinDegPerS = 10.0;
  device::SessionSummary s;
  s.cycles = 15;
  s.spinRateFinalDegPerS = 9.63;
  s.trackingErrorFinalMm = 0.512;
  device::SessionController c;
  c.kind = "spin_rate";
  c.CMm = 12.14;
  c.fHz = 0.51;
  c.efficiency = 0.692;
  c.updates = 14;
  c.skipped = 3;
  c.noiseFloorDegPerS = 0.0912;
  c.gyroNoiseDps = 0.303;
  c.message = "on target: ...";  // the loop's English, which the GUI must not show
  std::vector<QString> texts;
  for (bool saturated : {false, true}) {
    c.saturated = saturated;
    s.controller = c;
    texts.push_back(widgets::RunSummaryText::describe(s, spin));
  }
  c.saturated = false;
  c.belowNoiseFloor = true;
  s.controller = c;
  texts.push_back(widgets::RunSummaryText::describe(s, spin));
  EXPECT_TRUE(texts.back().contains(QStringLiteral("0.0912 °/s"))) << texts.back().toStdString();
  c.belowNoiseFloor = false;
  EXPECT_TRUE(texts[0].contains(QStringLiteral("9.6 °/s"))) << texts[0].toStdString();
  EXPECT_TRUE(texts[0].contains(QStringLiteral("3.7 %"))) << texts[0].toStdString();
  EXPECT_TRUE(texts[0].contains(QStringLiteral("12.1 mm"))) << texts[0].toStdString();
  EXPECT_TRUE(texts[1].contains(QStringLiteral("0.51 Hz"))) << texts[1].toStdString();
  device::RunPlan orbit;
  orbit.kind = device::PlanKind::kOrbit;
  c.kind = "orbit_learning";
  c.gain = 0.5;
  c.correctionMm = 2.3;
  for (bool saturated : {false, true}) {
    c.saturated = saturated;
    s.controller = c;
    texts.push_back(widgets::RunSummaryText::describe(s, orbit));
  }
  c.updates = 0;
  s.controller = c;
  texts.push_back(widgets::RunSummaryText::describe(s, orbit));
  // Every word left is on the allow-list: the model's symbols (the estimates' Xce, Xck, Xcf).
  for (const QString& text : texts) {
    for (const auto& m : kWord.globalMatch(text)) {
      EXPECT_TRUE(kAllowed.contains(m.captured())) << m.captured().toStdString() << " in\n"
                                                   << text.toStdString();
    }
  }
}

// The Experiments tab, before and after a sweep: its inputs, buttons, progress and status, and the
// figures' words that the sweep draws with (device/run/sweep_plot.h), all Japanese.
TEST_F(JapaneseText, TheExperimentsTabHasNoEnglish) {
  GuiOptions options;
  options.simulated = true;
  MainWindow& w = open(options);
  w.controlDock()->showPage(ControlDock::Page::kExperiments);
  QTest::qWait(200);
  widgets::SweepPanel& panel = *w.controlDock()->sweep();
  EXPECT_EQ(panel.startButton()->text(), QStringLiteral("スイープ開始"));
  EXPECT_EQ(w.controlDock()->tabs()->tabText(static_cast<int>(ControlDock::Page::kExperiments)),
            QStringLiteral("実験"));
  expectNoEnglish(w);
  const device::SweepPlotText text = panel.plotText();
  EXPECT_EQ(text.radiusTitle, "回転速度スイープ: 接触円の半径");
  EXPECT_EQ(panel.caption("paper"),
            QStringLiteral("シミュレーションの実験台 (論文のプリセット): 較正したモデルであり、"
                           "実測データではありません"));
  panel.setTargets(QStringLiteral("1, x"));
  QTest::mouseClick(panel.startButton(), Qt::LeftButton);
  EXPECT_EQ(panel.status(), QStringLiteral("目標: 「x」は 0 deg/s を超える速度ではありません。"));
  panel.setRunning(true);
  panel.setProgress(1, 4);
  EXPECT_EQ(panel.progressBar()->text(), QStringLiteral("4 回中 2 回目"));
  panel.setRunning(false);
  EXPECT_EQ(panel.progressBar()->text(), QStringLiteral("4 回中 1 回"));
  expectNoEnglish(w);
}

TEST_F(JapaneseText, TheMainWindowOnAReplayHasNoEnglish) {
  QTemporaryDir sessions;
  const std::filesystem::path session = recordOrbitSession(sessions.path().toStdString());
  ASSERT_FALSE(session.empty());
  GuiOptions options;
  options.replayDir = session.string();
  MainWindow& w = open(options);
  expectNoEnglish(w);
}

// The walk itself must catch English: an untranslated label is found, with its place.
TEST(JapaneseTextWalker, FlagsEnglishWordsAndNotUnitsOrPaths) {
  Walker walker;
  walker.add(QStringLiteral("label"),
             QStringLiteral("接続中：replay of /tmp/x/session (12 mm, 0.5 Hz)"));
  EXPECT_FALSE(walker.clean());
  EXPECT_NE(walker.report().find("\"replay\""), std::string::npos) << walker.report();
  EXPECT_EQ(walker.report().find("\"tmp\""), std::string::npos) << walker.report();
  Walker units;
  units.add(QStringLiteral("label"),
            QStringLiteral("<b>P = 29.0 mm</b>、IMU 50 Hz、Xc、samples.csv"));
  EXPECT_TRUE(units.clean()) << units.report();
}

}  // namespace
}  // namespace ballcloth::gui

namespace ballcloth::gui {
namespace {

// A real run failure, worded for the GUI: a run on the simulated hand that allows the fingertips
// 1 ms to reach the plan's start (they need tens of ms at the speed limit) times out positioning, and under the Japanese translation
// the text the GUI shows for it (DeviceText::runFailure, what HandController emits) is Japanese
// with the run's numbers, while the English error stays the CLI's.
TEST_F(JapaneseText, APositioningTimeoutIsWordedInJapanese) {
  device::SimulatedHandOptions o;
  o.timeScale = 0.0;
  device::SimulatedHand hand(o);
  ASSERT_EQ(hand.connect().message, "");
  device::RunOptions r;
  r.plan.kind = device::PlanKind::kSpin;
  r.map = model::fitLinearMap(r.params).map;
  r.positionTimeoutS = 0.001;
  device::RunController run(hand, r);
  ASSERT_EQ(run.start(), "");
  while (!run.done()) run.poll();
  ASSERT_EQ(run.failure().code, device::RunFailureCode::kPositioningTimeout)
      << static_cast<int>(run.state()) << " " << run.error();
  EXPECT_NE(run.error().find("did not reach the start position"), std::string::npos);
  const QString text = widgets::DeviceText::runFailure(run.failure());
  EXPECT_TRUE(text.contains(QStringLiteral("開始位置"))) << text.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("0.001 s"))) << text.toStdString();
  static const QRegularExpression english(QStringLiteral("[A-Za-z]{3,}"));
  EXPECT_FALSE(english.match(text).hasMatch()) << text.toStdString();
}

}  // namespace
}  // namespace ballcloth::gui
