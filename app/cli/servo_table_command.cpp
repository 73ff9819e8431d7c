// ballcloth-cli servo table: the servo's control table, EEPROM and RAM, each field with its name,
// value in its unit and raw value, as a person checks a servo.
#include <iomanip>
#include <sstream>

#include "app/cli/json_output.h"
#include "app/cli/servo_session.h"
#include "device/dynamixel/control_table.h"

namespace ballcloth::cli {
namespace {

namespace xm430 = device::xm430;

// The value as a person reads it: a baud for the Baud Rate code, else the raw value in its unit.
std::string valueText(const device::dxl::TableRow& row) {
  if (row.field.address == device::dxl::reg::kBaudRate.address) {
    const int baud = device::dxl::baudFromCode(static_cast<std::uint8_t>(row.raw));
    return baud > 0 ? std::to_string(baud) + " baud" : "unknown code";
  }
  if (row.field.unit[0] == '\0') return std::to_string(row.raw);
  std::ostringstream s;
  s << std::setprecision(6) << row.value << " " << row.field.unit;
  return s.str();
}

int runTable(const ServoTarget& t, Io& io) {
  return withServoBus(t, "table", io, [&](device::dxl::BusClient& bus) {
    device::dxl::ServoSetup setup(bus);
    const auto table = setup.readTable(static_cast<std::uint8_t>(t.id));
    if (!table.ok()) {
      return reportSetup(io, t, "table", {device::dxl::SetupError::kBus, table.status.message, {}});
    }
    if (t.json) {
      nlohmann::json rows = nlohmann::json::array();
      for (const auto& r : table.value) {
        rows.push_back({{"address", r.field.address},
                        {"size", r.field.size},
                        {"name", r.field.name},
                        {"area", xm430::accessName(r.field.access)},
                        {"raw", r.raw},
                        {"value", r.value},
                        {"unit", r.field.unit},
                        {"text", valueText(r)}});
      }
      printJson(io.out, {{"ok", true}, {"id", t.id}, {"baud", t.baud}, {"fields", rows}});
      return kExitOk;
    }
    io.out << "servo " << t.id << " at " << t.baud << " baud on " << t.port << "\n";
    io.out << std::left << std::setw(6) << "ADDR" << std::setw(24) << "NAME" << std::setw(11)
           << "AREA" << std::setw(20) << "VALUE"
           << "RAW\n";
    for (const auto& r : table.value) {
      io.out << std::left << std::setw(6) << r.field.address << std::setw(24) << r.field.name
             << std::setw(11) << xm430::accessName(r.field.access) << std::setw(20)
             << valueText(r) << r.raw << "\n";
    }
    return kExitOk;
  });
}

}  // namespace

void addServoTableCommand(CLI::App& servo, std::shared_ptr<ServoTarget> target, Action& action) {
  CLI::App* sub = servo.add_subcommand(
      "table", "Read the whole control table: name, EEPROM/RAM/read-only, value in its unit, raw");
  sub->callback([target, &action] { action = [target](Io& io) { return runTable(*target, io); }; });
}

}  // namespace ballcloth::cli
