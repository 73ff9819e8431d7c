// ballcloth: the operator GUI. Parses the command line before Qt starts so that a missing display
// is reported plainly (with the headless alternative) instead of Qt aborting.
#include <QApplication>
#include <QIcon>
#include <cstdio>
#include <string>
#include <vector>

#include "app/gui/app_settings.h"
#include "app/gui/demo_driver.h"
#include "app/gui/gui_options.h"
#include "app/gui/main_window.h"
#include "app/gui/translation.h"
#include "app/gui/ui_thread_priority.h"
#include "ballcloth_version.h"

int main(int argc, char** argv) {
  using namespace ballcloth;
  const std::vector<std::string> args(argv, argv + argc);
  const gui::GuiOptionsParse parsed = gui::parseGuiOptions(args);
  if (!parsed.options) {
    // As ballcloth-cli says it: the message names the option.
    std::fprintf(stderr, "ballcloth: %s\nRun with --help for usage.\n", parsed.error.c_str());
    return parsed.exitStatus;
  }
  const gui::GuiOptions& options = *parsed.options;
  if (options.help) {
    std::fputs(gui::guiUsage().c_str(), stdout);
    return 0;
  }
  if (options.version) {
    std::printf("ballcloth %s\n", kVersion);
    return 0;
  }
  if (!gui::hasDisplay(args)) {
    std::fprintf(
        stderr,
        "ballcloth: no display (DISPLAY and WAYLAND_DISPLAY are unset), so the GUI cannot "
        "open a window.\n"
        "  On a desktop, start it there; over ssh use 'ssh -X'; without a screen use\n"
        "    xvfb-run -a ballcloth --simulated --quit-after 5 --screenshot shot.png\n"
        "  (or, without the 3-D view, which needs OpenGL:\n"
        "    ballcloth -platform offscreen --simulated --quit-after 5 --screenshot shot.png)\n"
        "  or the headless program:\n"
        "    ballcloth-cli run --simulated --spin-deg-s 10 --f 0.5 --seconds 8\n");
    return 1;
  }

  // Before Qt starts a thread: those it starts for painting inherit this priority.
  const bool uiFirst = gui::raiseUiThreadPriority();
  if (options.bench) {
    std::printf(
        "bench: UI thread at niceness %s\n",
        uiFirst ? "-10" : "0 (a lower one was not granted: see README, Operating the bench)");
  }

  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("ballcloth"));
  QApplication::setOrganizationName(QStringLiteral("ballcloth"));
  QApplication::setApplicationVersion(QString::fromLatin1(kVersion));
  QApplication::setWindowIcon(QIcon(QStringLiteral(":/ballcloth.svg")));

  gui::AppSettings settings;
  const QString lang =
      options.language.empty() ? settings.language() : QString::fromStdString(options.language);
  QString languageError;
  gui::installTranslation(app, lang, &languageError);
  if (!languageError.isEmpty()) std::fprintf(stderr, "ballcloth: %s\n", qPrintable(languageError));
  if (!options.language.empty()) settings.setLanguage(lang);

  gui::MainWindow window(options, settings);
  window.show();

  gui::DemoDriver driver(options, window);
  QObject::connect(&driver, &gui::DemoDriver::finished, &app, &QApplication::quit);
  driver.start();
  return QApplication::exec();
}
