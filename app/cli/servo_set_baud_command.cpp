// ballcloth-cli servo set-baud: sets the servo's baud (EEPROM, torque off); the port follows and a
// PING at the new baud checks it.
#include "app/cli/servo_session.h"

namespace ballcloth::cli {

void addServoSetBaudCommand(CLI::App& servo, std::shared_ptr<ServoTarget> target, Action& action) {
  auto baud = std::make_shared<int>(57600);
  CLI::App* sub = servo.add_subcommand("set-baud", "Set the servo's baud (torque must be off)");
  sub->add_option("B", *baud, "the new baud")
      ->required()
      ->check(servoBaudCheck());
  sub->callback([target, baud, &action] {
    action = [target, baud](Io& io) {
      return withServoBus(*target, "set-baud", io, [&](device::dxl::BusClient& bus) {
        device::dxl::ServoSetup setup(bus);
        const auto r = setup.setBaud(static_cast<std::uint8_t>(target->id), *baud);
        return reportSetup(io, *target, "set-baud", r, {{"new_baud", *baud}});
      });
    };
  });
}

}  // namespace ballcloth::cli
