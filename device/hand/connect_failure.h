// Why a hand did not connect or could not be made, as data. The CLI prints message; the GUI words
// the code and its fields with tr() (widgets/common/device_text.h), so a translated UI shows the
// reason, the port and what to do in the operator's language.
#pragma once

#include <string>

#include "device/transport/transport.h"
#include "model/equilibrium_reason.h"

namespace ballcloth::device {

enum class ConnectFailureCode {
  kNone,
  kInvalidOptions,     // an option failed validation; message says which (not reachable from
                       // the GUI's bounded fields, so it is shown as it is)
  kMissingPorts,       // the serial hand needs both the servo and the IMU port
  kSamePort,           // the servo and IMU ports are one path (port)
  kPortOpen,           // link's port did not open; transport says why
  kServosSilent,       // the servo bus opened, the fingertip servos did not answer
  kServoSetup,         // the servos answered but refused the position limits or the bus watchdog
  kImuSilent,          // the IMU port opened but no WitMotion frames came at any baud tried
  kNoEquilibrium,      // the simulated ball has no equilibrium at the start heights: noEquilibrium
  kSessionUnreadable,  // the replay folder (port) is not a readable session; message says why
};

// Which of the serial hand's two links a failure is on.
enum class HandLink { kServoBus, kImu };

struct ConnectFailure {
  ConnectFailureCode code = ConnectFailureCode::kNone;
  HandLink link = HandLink::kServoBus;
  std::string port;  // the path concerned: a serial port, or the replay folder
  TransportError transport = TransportError::kNone;  // kPortOpen
  model::NoEquilibriumReason noEquilibrium;          // kNoEquilibrium
  std::string message;  // English and whole, for the CLI and logs; empty when ok()

  bool ok() const { return code == ConnectFailureCode::kNone; }
};

// How every English message of the serial hand names a link: "servo bus on P" / "IMU on P".
std::string linkOnPort(HandLink link, const std::string& port);
// "<servo bus|IMU> on <port>: <detail>".
std::string portMessage(HandLink link, const std::string& port, const std::string& detail);

// A failure with only a code, a port and its English message.
ConnectFailure connectFailure(ConnectFailureCode code, std::string port, std::string message);
// A port that did not open: "<servo bus|IMU> on <port>: <transport's message>".
ConnectFailure portOpenFailure(HandLink link, const std::string& port,
                               const TransportStatus& opened);

}  // namespace ballcloth::device
