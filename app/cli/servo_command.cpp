// ballcloth-cli servo: one servo's set-up on a bench, addressed by port, ID and baud: its control
// table, a new ID, baud or position limits, torque, reboot (device/dynamixel/servo_setup.h). Each
// subcommand lives in its own servo_*_command.cpp.
#include <memory>

#include "app/cli/command.h"
#include "app/cli/servo_session.h"
#include "app/common/numeric_options.h"

namespace ballcloth::cli {

void addServoCommand(CLI::App& app, Action& action) {
  auto target = std::make_shared<ServoTarget>();
  CLI::App* sub = app.add_subcommand(
      "servo",
      "Set up one Dynamixel servo: read its control table, give it an ID, baud or position "
      "limits, switch torque, reboot it. EEPROM settings need torque off. Find servos first with "
      "`scan`");
  sub->add_option("--servo-port", target->port, "the servo bus port")->required();
  sub->add_option("--id", target->id, "the servo's ID now")
      ->required()
      ->check(app::inRange(0, 252));
  sub->add_option("--baud", target->baud, "the baud the servo answers at now")
      ->capture_default_str()
      ->check(servoBaudCheck());
  sub->add_flag("--json", target->json, "print the result as JSON");
  sub->require_subcommand(1);
  addServoTableCommand(*sub, target, action);
  addServoSetIdCommand(*sub, target, action);
  addServoSetBaudCommand(*sub, target, action);
  addServoLimitsCommand(*sub, target, action);
  addServoRebootCommand(*sub, target, action);
  addServoTorqueCommand(*sub, target, action);
}

}  // namespace ballcloth::cli
