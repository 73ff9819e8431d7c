// ballcloth-cli servo limits: writes the Min and Max Position Limit (EEPROM, torque off) and reads
// them back.
#include <array>

#include "app/cli/servo_session.h"
#include "app/common/numeric_options.h"

namespace ballcloth::cli {

void addServoLimitsCommand(CLI::App& servo, std::shared_ptr<ServoTarget> target, Action& action) {
  auto limits = std::make_shared<std::array<int, 2>>(std::array<int, 2>{0, 4095});
  CLI::App* sub = servo.add_subcommand(
      "limits", "Set the Min and Max Position Limit in ticks, 0..4095 (torque must be off)");
  sub->add_option("MIN", (*limits)[0], "Min Position Limit, ticks")
      ->required()
      ->check(app::inRange(0, 4095));
  sub->add_option("MAX", (*limits)[1], "Max Position Limit, ticks")
      ->required()
      ->check(app::inRange(0, 4095));
  sub->callback([target, limits, &action] {
    action = [target, limits](Io& io) {
      return withServoBus(*target, "limits", io, [&](device::dxl::BusClient& bus) {
        device::dxl::ServoSetup setup(bus);
        const auto r =
            setup.setLimits(static_cast<std::uint8_t>(target->id), (*limits)[0], (*limits)[1]);
        return reportSetup(io, *target, "limits", r,
                           {{"min_ticks", (*limits)[0]}, {"max_ticks", (*limits)[1]}});
      });
    };
  });
}

}  // namespace ballcloth::cli
