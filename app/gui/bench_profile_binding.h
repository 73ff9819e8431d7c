// A bench profile (device/hand/bench_profile.h) as the main window uses it: the serial hand's
// ports (found again by USB serial number among the listed ports) and bauds for the connection
// panel, the fingertip calibration, the IMU's bias and tilt for every serial connection, the
// geometry for the parameters panel, and the set-up pages' starting values.
#pragma once

#include <QCoreApplication>
#include <QString>
#include <optional>
#include <vector>

#include "device/hand/bench_profile.h"
#include "device/transport/port_list.h"
#include "widgets/panels/connection_panel.h"

namespace ballcloth::gui {

struct OpenedProfile {
  QString path;
  device::BenchProfile profile;
  // base with the profile's ports and bauds as the rule says (kind unchanged), the calibration and
  // IMU correction the serial hand takes, and the geometry when the profile has one.
  widgets::ConnectionChoice choice;
  device::HandOptions hand;
  QString note;  // set when the file was read in an older form
};

struct ProfileOpen {
  std::optional<OpenedProfile> opened;
  QString error;         // set when opened is empty; names the file, the field and the value
  bool missing = false;  // the file is not there (a remembered profile deleted since)
};

// What a profile's ports (found again by USB serial number) do to the connection's.
enum class ProfilePorts {
  kKeep,       // the connection's stay (ports given on the command line)
  kFillEmpty,  // only the ports the connection lacks are taken
  kReplace,    // the profile's replace the connection's (a profile opened to connect with)
};

class BenchProfileText {
  Q_DECLARE_TR_FUNCTIONS(ballcloth::gui::BenchProfileText)

 public:
  static QString cannotOpen(const QString& path, const QString& why);
};

// Reads the profile at path and words what is wrong in the UI's language. It reads a file: call it
// off the UI thread (ProfileController does).
ProfileOpen openBenchProfile(const QString& path, const widgets::ConnectionChoice& base,
                             const std::vector<device::PortInfo>& ports,
                             ProfilePorts portsRule = ProfilePorts::kReplace);

}  // namespace ballcloth::gui
