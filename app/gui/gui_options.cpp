#include "app/gui/gui_options.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>

namespace ballcloth::gui {
namespace {

// Qt's command-line options that take a value (QGuiApplication / QApplication).
const std::set<std::string> kQtOptionsWithValue = {
    "-platform", "-platformpluginpath", "-platformtheme", "-plugin", "-qmljsdebugger", "-style",
    "-stylesheet", "-session", "-display", "-name", "-title", "-qwindowgeometry", "-qwindowicon",
    "-qwindowtitle", "-geometry", "-widgetcount"};
const std::set<std::string> kQtFlags = {"-reverse", "-nograb", "-dograb", "-sync", "-widgetcount"};

std::optional<double> parseNumber(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (errno != 0 || end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

std::string guiUsage() {
  return "Usage: ballcloth [--simulated | --servo-port PORT --imu-port PORT] [--demo spin|orbit]\n"
         "                 [--spin-deg-s W] [--record-dir DIR] [--replay SESSION_DIR]\n"
         "                 [--quit-after S] [--screenshot FILE] [--lang ja] [--bench]\n"
         "\n"
         "  --simulated          drive the simulated hand (the default when no port is given)\n"
         "  --servo-port PORT    Dynamixel bus of the bench hand, e.g. /dev/ttyUSB0\n"
         "  --imu-port PORT      the ball's IMU link, e.g. /dev/rfcomm0\n"
         "  --demo spin|orbit    start a spin or an orbit run as soon as the hand is ready\n"
         "  --spin-deg-s W       target spin rate for spin runs, deg/s (default 30)\n"
         "  --record-dir DIR     where runs are recorded (one folder per run)\n"
         "  --replay DIR         open a recorded session for replay\n"
         "  --quit-after S       quit after S seconds (demos, tests)\n"
         "  --screenshot FILE    save the whole window as PNG just before --quit-after quits\n"
         "  --lang LANG          user-interface language (ja, en); default: the system locale\n"
         "  --bench              print frame times and UI-thread stalls when quitting\n"
         "  --help, --version\n";
}

GuiOptionsParse parseGuiOptions(const std::vector<std::string>& args) {
  GuiOptions o;
  auto fail = [](const std::string& message) { return GuiOptionsParse{std::nullopt, message}; };
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& arg = args[i];
    std::string name = arg;
    std::optional<std::string> inlineValue;
    if (arg.rfind("--", 0) == 0) {
      if (const auto eq = arg.find('='); eq != std::string::npos) {
        name = arg.substr(0, eq);
        inlineValue = arg.substr(eq + 1);
      }
    }
    auto value = [&](std::string& out) -> bool {
      if (inlineValue) {
        out = *inlineValue;
        return true;
      }
      if (i + 1 >= args.size()) return false;
      out = args[++i];
      return true;
    };
    auto number = [&](std::optional<double>& out, bool positive) -> std::string {
      std::string text;
      if (!value(text)) return name + " needs a number";
      const auto v = parseNumber(text);
      if (!v) return name + " needs a number, not '" + text + "'";
      if (positive ? *v <= 0.0 : *v < 0.0) {
        return name + " must be " + (positive ? "positive" : "zero or more") + ", not " + text;
      }
      out = v;
      return {};
    };

    if (name == "--help" || name == "-h") {
      o.help = true;
    } else if (name == "--version") {
      o.version = true;
    } else if (name == "--simulated") {
      o.simulated = true;
    } else if (name == "--bench") {
      o.bench = true;
    } else if (name == "--servo-port" || name == "--imu-port" || name == "--record-dir" ||
               name == "--replay" || name == "--screenshot" || name == "--lang") {
      std::string v;
      if (!value(v) || v.empty()) return fail(name + " needs a value");
      if (name == "--servo-port") o.servoPort = v;
      if (name == "--imu-port") o.imuPort = v;
      if (name == "--record-dir") o.recordDir = v;
      if (name == "--replay") o.replayDir = v;
      if (name == "--screenshot") o.screenshotPath = v;
      if (name == "--lang") o.language = v;
    } else if (name == "--demo") {
      std::string v;
      if (!value(v)) return fail("--demo needs spin or orbit");
      if (v == "spin") {
        o.demo = Demo::kSpin;
      } else if (v == "orbit") {
        o.demo = Demo::kOrbit;
      } else {
        return fail("--demo must be spin or orbit, not '" + v + "'");
      }
    } else if (name == "--spin-deg-s") {
      if (auto e = number(o.spinDegPerS, false); !e.empty()) return fail(e);
    } else if (name == "--quit-after") {
      if (auto e = number(o.quitAfterS, true); !e.empty()) return fail(e);
    } else if (kQtOptionsWithValue.count(arg) != 0) {
      ++i;  // Qt's, with its value: QApplication reads it
    } else if (kQtFlags.count(arg) != 0) {
      // Qt's flag
    } else {
      return fail("unknown option '" + arg + "'");
    }
  }
  if (o.simulated && (!o.servoPort.empty() || !o.imuPort.empty())) {
    return fail("--simulated and --servo-port/--imu-port exclude each other: choose one hand");
  }
  if (o.servoPort.empty() != o.imuPort.empty()) {
    return fail("the bench hand needs both --servo-port and --imu-port");
  }
  if (!o.replayDir.empty() && (o.simulated || !o.servoPort.empty() || o.demo != Demo::kNone)) {
    return fail("--replay plays a recorded session: it cannot be combined with a hand or --demo");
  }
  if (!o.screenshotPath.empty() && !o.quitAfterS) {
    return fail("--screenshot is taken just before --quit-after ends the program: give --quit-after");
  }
  return GuiOptionsParse{o, {}};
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
