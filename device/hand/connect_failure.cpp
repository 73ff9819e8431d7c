#include "device/hand/connect_failure.h"

namespace ballcloth::device {

std::string linkOnPort(HandLink link, const std::string& port) {
  return (link == HandLink::kServoBus ? "servo bus on " : "IMU on ") + port;
}

std::string portMessage(HandLink link, const std::string& port, const std::string& detail) {
  return linkOnPort(link, port) + ": " + detail;
}

ConnectFailure connectFailure(ConnectFailureCode code, std::string port, std::string message) {
  ConnectFailure f;
  f.code = code;
  f.port = std::move(port);
  f.message = std::move(message);
  return f;
}

ConnectFailure portOpenFailure(HandLink link, const std::string& port,
                               const TransportStatus& opened) {
  ConnectFailure f;
  f.code = ConnectFailureCode::kPortOpen;
  f.link = link;
  f.port = port;
  f.transport = opened.error;
  f.message = portMessage(link, port, opened.message);
  return f;
}

}  // namespace ballcloth::device
