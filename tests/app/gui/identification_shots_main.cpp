// Screenshots of the simulated-bench editor (the connection panel on the Setup page, a custom bench
// started from the paper preset: a calibrated model, not data) and of identification from an
// excitation session recorded for the occasion on a simulated bench with spin efficiency 0.6 and
// a 78 mm (a model, not data): the result dialog, and the main window once the identified model
// plans. Not a unit test: run under Xvfb, e.g.
//   xvfb-run -a -s "-screen 0 1280x800x24" ballcloth-identification-shots OUT_DIR [ja]
// writes OUT_DIR/bench_editor.png, identification.png and identified_planning.png.
#include <QAction>
#include <QApplication>
#include <QDir>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <cstdio>

#include "app/gui/app_settings.h"
#include "app/gui/identification_binding.h"
#include "app/gui/identification_dialog.h"
#include "app/gui/main_window.h"
#include "app/gui/translation.h"
#include "tests/app/gui/recorded_session_support.h"

using namespace ballcloth;

namespace {

bool save(QWidget& w, const QString& path) {
  QTest::qWait(300);  // let the last layout and paint through
  const bool ok = w.grab().save(path);
  std::printf("%s %s\n", ok ? "wrote" : "could not write", qPrintable(path));
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  QStandardPaths::setTestModeEnabled(true);
  QApplication app(argc, argv);
  if (argc < 2) {
    std::fprintf(stderr, "usage: ballcloth-identification-shots OUT_DIR [ja]\n");
    return 2;
  }
  const QDir out(QString::fromLocal8Bit(argv[1]));
  if (argc > 2) gui::installTranslation(app, QString::fromLocal8Bit(argv[2]));
  QTemporaryDir work;

  gui::AppSettings settings(work.filePath(QStringLiteral("settings.ini")));
  widgets::ConnectionChoice choice;
  choice.bench = *device::benchPreset("paper");
  choice.bench.a = 78.0;
  choice.bench.preset = "paper+overrides";
  settings.setConnection(choice);
  gui::GuiOptions options;
  options.simulated = true;
  options.recordDir = work.filePath(QStringLiteral("sessions")).toStdString();
  gui::MainWindow w(options, settings);
  w.resize(1280, 800);
  w.show();
  if (!QTest::qWaitFor([&] { return w.controller().isConnected(); }, 20000)) return 1;
  // The editor takes edits while no hand is connected.
  w.controller().disconnectHand();
  if (!QTest::qWaitFor(
          [&] { return !w.controller().isConnected() && !w.controller().isDisconnecting(); },
          20000))
    return 1;
  w.controlDock()->showPage(gui::ControlDock::Page::kSetup);
  bool ok = save(w, out.filePath(QStringLiteral("bench_editor.png")));

  device::BenchModel misfit;
  misfit.spinEfficiency = 0.6;
  misfit.a = 78.0;
  misfit.preset = "ideal+overrides";
  const auto session = gui::recordExcitationSession(
      work.filePath(QStringLiteral("recorded")).toStdString(), 30.0, misfit);
  gui::IdentificationBinding& identification = w.identification();
  identification.identifySessions({QString::fromStdString(session.string())});
  if (!QTest::qWaitFor([&] { return !identification.service().busy(); }, 60000)) return 1;
  if (gui::IdentificationDialog* dialog = identification.dialog()) {
    ok = save(*dialog, out.filePath(QStringLiteral("identification.png"))) && ok;
    dialog->hide();
  }
  w.connectSimulated();
  if (!QTest::qWaitFor([&] { return w.controller().isConnected(); }, 20000)) return 1;
  w.menus().actions().useIdentified->trigger();
  w.controlDock()->showPage(gui::ControlDock::Page::kSpin);
  ok = save(w, out.filePath(QStringLiteral("identified_planning.png"))) && ok;
  w.controller().disconnectHand();
  return ok ? 0 : 1;
}
