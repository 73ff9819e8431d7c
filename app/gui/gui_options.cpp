#include "app/gui/gui_options.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdlib>
#include <set>

#include "app/common/numeric_options.h"
#include "device/recording/session_plan.h"
#include "model/number_text.h"

namespace ballcloth::gui {
namespace {

// Qt's command-line options (QGuiApplication / QApplication): QApplication reads them from argv,
// so they are taken out before CLI11 sees the rest.
const std::set<std::string> kQtOptionsWithValue = {
    "-platform", "-platformpluginpath", "-platformtheme", "-plugin",       "-qmljsdebugger",
    "-style",    "-stylesheet",         "-session",       "-display",      "-name",
    "-title",    "-qwindowgeometry",    "-qwindowicon",   "-qwindowtitle", "-geometry"};
const std::set<std::string> kQtFlags = {"-reverse", "-nograb", "-dograb", "-sync", "-widgetcount"};

// argv without the program and without Qt's options.
std::vector<std::string> ourArguments(const std::vector<std::string>& args) {
  std::vector<std::string> ours;
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (kQtOptionsWithValue.count(args[i]) != 0) {
      ++i;  // and its value
    } else if (kQtFlags.count(args[i]) == 0) {
      ours.push_back(args[i]);
    }
  }
  return ours;
}

const CLI::Validator kNotEmpty(
    [](const std::string& v) { return v.empty() ? std::string("needs a value") : std::string(); },
    "");

// The one description of the command line, for parsing and for --help.
struct Parser {
  CLI::App app{"ballcloth: the operator GUI of the ball-on-cloth bench", "ballcloth"};
  GuiOptions o;
  std::string demo;
  double spinDegPerS = 0.0;
  double quitAfterS = 0.0;

  Parser() {
    app.set_help_flag("-h,--help", "print this help and exit");
    app.add_flag("--version", o.version, "print the program's version and exit");
    app.add_flag("--simulated", o.simulated,
                 "drive the simulated hand (the default when no port is given)");
    app.add_option("--servo-port", o.servoPort,
                   "Dynamixel bus of the bench hand, e.g. /dev/ttyUSB0")
        ->check(kNotEmpty);
    app.add_option("--imu-port", o.imuPort, "the ball's IMU link, e.g. /dev/rfcomm0")
        ->check(kNotEmpty);
    app.add_option("--demo", demo, "start a spin or an orbit run as soon as the hand is ready")
        ->check(CLI::IsMember({"spin", "orbit"}));
    app.add_option("--spin-deg-s", spinDegPerS,
                   "target spin rate for spin runs, deg/s (default " +
                       model::numberText(device::kDefaultSpinDegPerS) + " at " +
                       model::numberText(device::kDefaultSpinFHz) + " Hz)")
        ->check(app::atLeastZero());
    app.add_option("--record-dir", o.recordDir, "where runs are recorded (one folder per run)")
        ->check(kNotEmpty);
    app.add_option("--replay", o.replayDir, "open a recorded session folder for replay")
        ->check(kNotEmpty);
    app.add_option("--profile", o.profileFile,
                   "bench profile to open and connect the bench hand with (ports by USB serial, "
                   "bauds, calibration, IMU bias and tilt, geometry); default: the last profile "
                   "opened or saved, without connecting it")
        ->check(CLI::ExistingFile);
    app.add_option("--quit-after", quitAfterS, "quit after S seconds (demos, tests)")
        ->check(app::positive());
    app.add_option("--screenshot", o.screenshotPath,
                   "save the whole window as PNG just before --quit-after quits")
        ->check(kNotEmpty);
    app.add_option("--lang", o.language,
                   "user-interface language (ja, en); default: the system locale")
        ->check(kNotEmpty);
    app.add_flag("--bench", o.bench, "print frame times and UI-thread stalls when quitting");
    app.footer(
        "Qt's own options (-platform NAME, -style NAME, -reverse, ...) are passed on to Qt.");
    app::refuseNonFiniteNumbers(app);
  }
};

GuiOptionsParse refuse(const std::string& message) {
  GuiOptionsParse r;
  r.error = message;
  r.exitStatus = kGuiExitUsage;
  return r;
}

}  // namespace

std::string guiUsage() { return Parser().app.help(); }

std::vector<app::NumericOption> guiNumericOptions() { return app::numericOptions(Parser().app); }

GuiOptionsParse parseGuiOptions(const std::vector<std::string>& args) {
  Parser p;
  std::vector<std::string> ours = ourArguments(args);
  std::reverse(ours.begin(), ours.end());  // CLI11 takes them last first
  try {
    p.app.parse(ours);
  } catch (const CLI::CallForHelp&) {
    p.o.help = true;
  } catch (const CLI::ParseError& e) {
    return refuse(e.what());
  }
  GuiOptions o = p.o;
  if (p.app.count("--spin-deg-s") > 0) o.spinDegPerS = p.spinDegPerS;
  if (p.app.count("--quit-after") > 0) o.quitAfterS = p.quitAfterS;
  if (p.demo == "spin") o.demo = Demo::kSpin;
  if (p.demo == "orbit") o.demo = Demo::kOrbit;
  if (o.help || o.version) return GuiOptionsParse{o, {}, 0};
  if (o.simulated && (!o.servoPort.empty() || !o.imuPort.empty())) {
    return refuse("--simulated and --servo-port/--imu-port exclude each other: choose one hand");
  }
  if (o.servoPort.empty() != o.imuPort.empty()) {
    return refuse("the bench hand needs both --servo-port and --imu-port");
  }
  if (!o.profileFile.empty() && o.simulated) {
    return refuse("--profile opens a bench profile for the bench hand: it cannot be combined "
                  "with --simulated");
  }
  if (!o.replayDir.empty() && (o.simulated || !o.servoPort.empty() || o.demo != Demo::kNone)) {
    return refuse("--replay plays a recorded session: it cannot be combined with a hand or --demo");
  }
  if (!o.screenshotPath.empty() && !o.quitAfterS) {
    return refuse(
        "--screenshot is taken just before --quit-after ends the program: give --quit-after");
  }
  return GuiOptionsParse{o, {}, 0};
}

bool hasDisplay(const std::vector<std::string>& args) {
  std::string platform;
  if (const char* env = std::getenv("QT_QPA_PLATFORM")) platform = env;
  for (std::size_t i = 1; i + 1 < args.size(); ++i) {
    if (args[i] == "-platform") platform = args[i + 1];
  }
  if (!platform.empty() && platform.rfind("xcb", 0) != 0 && platform.rfind("wayland", 0) != 0) {
    return true;  // offscreen, minimal, vnc, eglfs, linuxfb need no X or Wayland server
  }
  const char* x = std::getenv("DISPLAY");
  const char* wl = std::getenv("WAYLAND_DISPLAY");
  return (x && *x) || (wl && *wl);
}

}  // namespace ballcloth::gui
