#include "app/gui/startup_choice.h"

namespace ballcloth::gui {

StartupChoice chooseStartup(const GuiOptions& options, const StartupSettings& settings) {
  StartupChoice c;
  c.connection = settings.connection;
  const bool portsGiven = !options.servoPort.empty();
  if (portsGiven) {
    c.connection.kind = device::HandKind::kSerial;
    c.connection.serial.servoPort = options.servoPort;
    c.connection.serial.imuPort = options.imuPort;
  } else if (options.simulated || c.connection.serial.servoPort.empty()) {
    c.connection.kind = device::HandKind::kSimulated;  // nothing configured: the simulated hand
  }

  c.profileAsked = !options.profileFile.empty();
  c.profilePath = c.profileAsked ? options.profileFile : settings.benchProfilePath;
  // Ports typed on the command line are the operator's newest word on them; a profile asked for
  // is newer than the last connection, the one remembered is not.
  if (portsGiven) {
    c.profilePorts = ProfilePorts::kKeep;
  } else if (c.profileAsked) {
    c.profilePorts = ProfilePorts::kReplace;
  }

  if (!options.replayDir.empty()) {
    c.start = StartupChoice::Start::kReplay;
    c.replayDir = options.replayDir;
  } else if (c.profileAsked && !options.simulated) {
    c.start = StartupChoice::Start::kConnectBench;
    c.connection.kind = device::HandKind::kSerial;
  }
  return c;
}

}  // namespace ballcloth::gui
