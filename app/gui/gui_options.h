// The operator GUI's command line (README, "Operating the bench with `ballcloth`"):
//   ballcloth [--simulated | --servo-port P --imu-port P] [--demo spin|orbit] [--spin-deg-s W]
//             [--record-dir DIR] [--replay SESSION_DIR] [--quit-after S] [--screenshot FILE]
//             [--profile FILE] [--lang ja] [--bench]
// Parsed with CLI11 as ballcloth-cli and ballcloth-sim parse theirs (one style of --help and of
// error messages across the three), before the QApplication exists (the display check needs it),
// so this is plain C++ with no Qt: the result is a struct or an error message for a person that
// names the option. Qt's own options (-platform, -style, ...) are left in argv for QApplication.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/common/numeric_options.h"

namespace ballcloth::gui {

enum class Demo { kNone, kSpin, kOrbit };

struct GuiOptions {
  bool simulated = false;  // explicitly asked for; the simulated hand is also the default
  std::string servoPort;
  std::string imuPort;
  Demo demo = Demo::kNone;
  std::optional<double> spinDegPerS;
  std::string recordDir;   // empty: the settings' folder (default: a sessions folder in app data)
  std::string replayDir;
  std::string profileFile;  // a bench profile to open; empty: the last one opened or saved
  std::optional<double> quitAfterS;
  std::string screenshotPath;
  std::string language;    // "ja", "en"; empty: the system locale
  bool bench = false;      // print frame times and UI-thread stalls at exit
  bool help = false;
  bool version = false;
};

// The exit status of a bad command line, as for ballcloth-cli and ballcloth-sim.
inline constexpr int kGuiExitUsage = 2;

struct GuiOptionsParse {
  std::optional<GuiOptions> options;
  std::string error;   // set when options is empty
  int exitStatus = 0;  // kGuiExitUsage when options is empty
};

// Parses argv (argv[0] is the program). Qt's own options (-platform, -style, ...) are left for
// QApplication and skipped here. --help sets help (guiUsage() is the text), --version version.
GuiOptionsParse parseGuiOptions(const std::vector<std::string>& args);

std::string guiUsage();

// Every numeric option of the command line, for the test that feeds each one nan and inf.
std::vector<app::NumericOption> guiNumericOptions();

// True when there is a display to open a window on: DISPLAY or WAYLAND_DISPLAY set, or a
// -platform / QT_QPA_PLATFORM that needs none (offscreen, minimal, vnc...).
bool hasDisplay(const std::vector<std::string>& args);

}  // namespace ballcloth::gui
