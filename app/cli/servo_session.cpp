#include "app/cli/servo_session.h"

#include "app/cli/command_bus.h"
#include "app/cli/json_output.h"
#include "device/dynamixel/x_series_bauds.h"
#include "device/transport/open_transport.h"

namespace ballcloth::cli {

int withServoBus(const ServoTarget& target, const std::string& command, Io& io,
                 const std::function<int(device::dxl::BusClient&)>& f) {
  auto transport = device::makeTransport(target.port);
  const device::TransportStatus opened = transport->open(target.baud);
  if (!opened.ok()) return reportFailure(io, "servo " + command, opened.message, kExitFailure, target.json);
  device::dxl::BusClient bus(std::move(transport), kCommandBusOptions);
  return f(bus);
}

CLI::Validator servoBaudCheck() {
  return CLI::IsMember(std::vector<int>(device::dxl::kXSeriesBauds.begin(),
                                        device::dxl::kXSeriesBauds.end()));
}

std::string collisionAdvice() {
  return "two servos share an ID: connect one servo at a time, give each its own ID with "
         "`ballcloth-cli servo --servo-port P --id N set-id M`, then connect them together again";
}

int reportSetup(Io& io, const ServoTarget& target, const std::string& command,
                const device::dxl::SetupResult& result, nlohmann::json extra) {
  using device::dxl::SetupError;
  if (result.ok()) {
    if (target.json) {
      extra["ok"] = true;
      extra["command"] = command;
      extra["id"] = target.id;
      extra["verified"] = result.verified;
      printJson(io.out, extra);
    } else {
      io.out << "ok: " << result.verified << "\n";
    }
    return kExitOk;
  }
  std::string message = result.message;
  const std::string servo =
      "ballcloth-cli servo --servo-port " + target.port + " --id " + std::to_string(target.id);
  switch (result.error) {
    case SetupError::kTorqueOn:
      message += "; turn it off with `" + servo +
                 " torque off` (the servo goes limp: hold what it carries) and try again";
      break;
    case SetupError::kNotVerified:
      message += " (`ballcloth-cli scan --servo-port " + target.port + "` shows where it is)";
      break;
    case SetupError::kBus:
      message += " (`ballcloth-cli scan --servo-port " + target.port +
                 "` finds the servos at any ID and baud)";
      break;
    default:
      break;
  }
  const int status = result.error == SetupError::kInvalidArgument ? kExitUsage : kExitFailure;
  if (target.json) {
    extra["ok"] = false;
    extra["command"] = command;
    extra["error"] = message;
    printJson(io.out, extra);
    io.err << "ballcloth-cli servo " << command << ": " << message << "\n";
    return status;
  }
  return reportFailure(io, "servo " + command, message, status, false);
}

}  // namespace ballcloth::cli
