// What the `ballcloth-cli servo` subcommands share: the servo they address (port, ID, baud), opening
// the bus to it, and reporting a set-up step (device/dynamixel/servo_setup.h) for people or as JSON.
#pragma once

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "app/cli/command.h"
#include "device/dynamixel/bus_client.h"
#include "device/dynamixel/servo_setup.h"

namespace ballcloth::cli {

struct ServoTarget {
  std::string port;
  int id = 1;
  int baud = 57600;
  bool json = false;
};

// Opens target.port at target.baud and runs f on a bus client over it; an open failure is
// reported (as `servo <command>`) and returns kExitFailure.
int withServoBus(const ServoTarget& target, const std::string& command, Io& io,
                 const std::function<int(device::dxl::BusClient&)>& f);

// Reports a set-up step: "ok: <verified>" or the failure, worded with what to do (torque off, a
// free ID, a scan). JSON: {"ok", "command", "id", "verified"} or {"ok": false, "error"} plus extra.
int reportSetup(Io& io, const ServoTarget& target, const std::string& command,
                const device::dxl::SetupResult& result, nlohmann::json extra = nlohmann::json::object());

// Accepts only the bauds the X series has (device/dynamixel/control_table.h).
CLI::Validator servoBaudCheck();

// What to do about two servos on one ID.
std::string collisionAdvice();

// Each adds one subcommand of `servo` that works on target.
void addServoTableCommand(CLI::App& servo, std::shared_ptr<ServoTarget> target, Action& action);
void addServoSetIdCommand(CLI::App& servo, std::shared_ptr<ServoTarget> target, Action& action);
void addServoSetBaudCommand(CLI::App& servo, std::shared_ptr<ServoTarget> target, Action& action);
void addServoLimitsCommand(CLI::App& servo, std::shared_ptr<ServoTarget> target, Action& action);
void addServoRebootCommand(CLI::App& servo, std::shared_ptr<ServoTarget> target, Action& action);
void addServoTorqueCommand(CLI::App& servo, std::shared_ptr<ServoTarget> target, Action& action);

}  // namespace ballcloth::cli
