// ballcloth-cli servo set-id: gives the servo a new ID (EEPROM, torque off), refused when another
// servo has it, and checked by a PING at the new ID.
#include "app/cli/servo_session.h"
#include "app/common/numeric_options.h"

namespace ballcloth::cli {

void addServoSetIdCommand(CLI::App& servo, std::shared_ptr<ServoTarget> target, Action& action) {
  auto newId = std::make_shared<int>(1);
  CLI::App* sub = servo.add_subcommand("set-id", "Give the servo a new ID (torque must be off)");
  sub->add_option("N", *newId, "the new ID, 0..252")->required()->check(app::inRange(0, 252));
  sub->callback([target, newId, &action] {
    action = [target, newId](Io& io) {
      return withServoBus(*target, "set-id", io, [&](device::dxl::BusClient& bus) {
        device::dxl::ServoSetup setup(bus);
        const auto r = setup.setId(static_cast<std::uint8_t>(target->id),
                                   static_cast<std::uint8_t>(*newId));
        return reportSetup(io, *target, "set-id", r, {{"new_id", *newId}});
      });
    };
  });
}

}  // namespace ballcloth::cli
