// ballcloth-cli servo reboot: restarts the servo (clears a hardware alert; torque is off after) and
// waits until it answers again.
#include "app/cli/servo_session.h"

namespace ballcloth::cli {

void addServoRebootCommand(CLI::App& servo, std::shared_ptr<ServoTarget> target, Action& action) {
  CLI::App* sub = servo.add_subcommand(
      "reboot", "Restart the servo (clears a hardware alert; torque is off afterwards)");
  sub->callback([target, &action] {
    action = [target](Io& io) {
      return withServoBus(*target, "reboot", io, [&](device::dxl::BusClient& bus) {
        device::dxl::ServoSetup setup(bus);
        return reportSetup(io, *target, "reboot", setup.reboot(static_cast<std::uint8_t>(target->id)));
      });
    };
  });
}

}  // namespace ballcloth::cli
