// What `ballcloth-cli ports` prints for a list of serial ports (device/transport/port_list.h): a
// table for people, or JSON for scripts. Pure (a list in, text out), so the tests give it lists of
// USB, Bluetooth and native ports this machine does not have.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "device/transport/port_list.h"

namespace ballcloth::cli {

// "usb", "bluetooth", "native", "pseudo-terminal" or "unknown".
std::string portKindName(device::PortKind kind);
// "0403:6014" (lowercase hex, as lsusb prints it), or empty when the port is not USB or the IDs
// are unknown.
std::string vidPid(const device::PortInfo& port);

// {"ok": true, "ports": [{"path", "kind", "description", "vid_pid", "serial_number",
// "manufacturer", "product"}, ...]}; unknown fields are null.
nlohmann::json portsJson(const std::vector<device::PortInfo>& ports);

// One header line and one line per port (PATH KIND VID:PID SERIAL DESCRIPTION, "-" for unknown), or
// "no serial ports found" and where pseudo-terminals went.
void printPortsTable(std::ostream& out, const std::vector<device::PortInfo>& ports);

}  // namespace ballcloth::cli
