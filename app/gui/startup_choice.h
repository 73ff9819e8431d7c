// What the GUI does first, decided from the command line and the settings alone: which hand the
// Connection panel shows and connects, which bench profile opens first, and whether a recorded
// session is replayed instead. A pure function (no files read, no ports listed), so that the rules
// are tested as a table; MainWindow carries the choice out.
//
// The rules: the command line wins over the settings. --servo-port/--imu-port choose the bench
// hand on those ports; --simulated, or no bench configured, the simulated hand; else the last
// connection. --profile opens that profile and connects the bench hand with its ports (unless
// --replay says otherwise; ports on the command line stay); without --profile the
// profile used last fills in the bench's settings (calibration, IMU correction, geometry) and
// only the ports the last connection lacks, and a file that has gone since is passed over
// quietly. --replay opens the session instead of connecting a hand.
#pragma once

#include <string>

#include "app/gui/bench_profile_binding.h"
#include "app/gui/gui_options.h"
#include "widgets/panels/connection_panel.h"

namespace ballcloth::gui {

// What the settings remember that the start-up choice needs.
struct StartupSettings {
  widgets::ConnectionChoice connection;  // the last connection
  std::string benchProfilePath;          // the profile last opened or saved; empty: none
};

struct StartupChoice {
  enum class Start {
    kConnect,       // connect `connection` (after the profile, when one opens first)
    kConnectBench,  // connect the bench hand with the profile's ports once it is open
    kReplay,        // open replayDir
  };

  widgets::ConnectionChoice connection;  // what the Connection panel shows
  Start start = Start::kConnect;
  std::string profilePath;    // open this bench profile first; empty: none
  bool profileAsked = false;  // named on the command line: a missing file is an error then
  // What the profile's ports (found again by USB serial) do to connection's.
  ProfilePorts profilePorts = ProfilePorts::kFillEmpty;
  std::string replayDir;  // kReplay: the session folder
};

StartupChoice chooseStartup(const GuiOptions& options, const StartupSettings& settings);

}  // namespace ballcloth::gui
