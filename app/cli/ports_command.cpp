// ballcloth-cli ports: the serial ports this machine has (libserialport, device/transport/
// port_list.h), to find the servo adapter and the IMU's Bluetooth port before `run`.
#include <memory>

#include "app/cli/command.h"
#include "app/cli/json_output.h"
#include "app/cli/ports_listing.h"
#include "device/transport/port_list.h"

namespace ballcloth::cli {
namespace {

struct PortsOptions {
  bool json = false;
};

int runPorts(const PortsOptions& o, Io& io) {
  const std::vector<device::PortInfo> ports = device::listPorts();
  if (o.json) {
    printJson(io.out, portsJson(ports));
  } else {
    printPortsTable(io.out, ports);
  }
  return kExitOk;
}

}  // namespace

void addPortsCommand(CLI::App& app, Action& action) {
  auto opts = std::make_shared<PortsOptions>();
  CLI::App* sub = app.add_subcommand(
      "ports", "List the serial ports (path, kind, USB VID:PID and serial number, description)");
  sub->add_flag("--json", opts->json, "print the list as JSON");
  sub->callback([opts, &action] { action = [opts](Io& io) { return runPorts(*opts, io); }; });
}

}  // namespace ballcloth::cli
