// ballcloth-cli servo torque on|off: switches the servo's torque, which EEPROM writes need off.
#include "app/cli/servo_session.h"

namespace ballcloth::cli {

void addServoTorqueCommand(CLI::App& servo, std::shared_ptr<ServoTarget> target, Action& action) {
  auto state = std::make_shared<std::string>();
  CLI::App* sub = servo.add_subcommand(
      "torque", "Switch torque on or off (off: the servo goes limp; EEPROM writes need it off)");
  sub->add_option("STATE", *state, "on or off")->required()->check(CLI::IsMember({"on", "off"}));
  sub->callback([target, state, &action] {
    action = [target, state](Io& io) {
      return withServoBus(*target, "torque", io, [&](device::dxl::BusClient& bus) {
        device::dxl::ServoSetup setup(bus);
        const bool on = *state == "on";
        return reportSetup(io, *target, "torque", setup.setTorque(static_cast<std::uint8_t>(target->id), on),
                           {{"torque", on}});
      });
    };
  });
}

}  // namespace ballcloth::cli
