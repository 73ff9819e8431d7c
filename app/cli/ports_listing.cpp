#include "app/cli/ports_listing.h"

#include <algorithm>
#include <array>
#include <cstdio>

namespace ballcloth::cli {
namespace {

nlohmann::json orNull(const std::string& s) {
  return s.empty() ? nlohmann::json() : nlohmann::json(s);
}

// What a person recognises the adapter by: the USB product (and maker), else the system's name.
std::string descriptionOf(const device::PortInfo& p) {
  std::string d = !p.product.empty() ? p.product : p.description;
  if (!p.manufacturer.empty() && d.find(p.manufacturer) == std::string::npos) {
    d += (d.empty() ? "" : " ") + std::string("(") + p.manufacturer + ")";
  }
  return d;
}

}  // namespace

std::string portKindName(device::PortKind kind) {
  switch (kind) {
    case device::PortKind::kUsb:
      return "usb";
    case device::PortKind::kBluetooth:
      return "bluetooth";
    case device::PortKind::kNative:
      return "native";
    case device::PortKind::kPseudoTerminal:
      return "pseudo-terminal";
    case device::PortKind::kUnknown:
      break;
  }
  return "unknown";
}

std::string vidPid(const device::PortInfo& port) {
  if (port.usbVid < 0 || port.usbPid < 0) return {};
  std::array<char, 16> id{};
  std::snprintf(id.data(), id.size(), "%04x:%04x", port.usbVid & 0xFFFF, port.usbPid & 0xFFFF);
  return id.data();
}

nlohmann::json portsJson(const std::vector<device::PortInfo>& ports) {
  nlohmann::json list = nlohmann::json::array();
  for (const device::PortInfo& p : ports) {
    list.push_back({{"path", p.path},
                    {"kind", portKindName(p.kind)},
                    {"description", orNull(p.description)},
                    {"vid_pid", orNull(vidPid(p))},
                    {"serial_number", orNull(p.serialNumber)},
                    {"manufacturer", orNull(p.manufacturer)},
                    {"product", orNull(p.product)}});
  }
  return {{"ok", true}, {"ports", list}};
}

void printPortsTable(std::ostream& out, const std::vector<device::PortInfo>& ports) {
  if (ports.empty()) {
    out << "no serial ports found\n"
        << "(pseudo-terminals, such as ballcloth-sim's, are not listed: pass their paths "
           "directly)\n";
    return;
  }
  using Row = std::array<std::string, 5>;
  std::vector<Row> rows{{"PATH", "KIND", "VID:PID", "SERIAL", "DESCRIPTION"}};
  for (const device::PortInfo& p : ports) {
    const std::string id = vidPid(p);
    const std::string description = descriptionOf(p);
    rows.push_back({p.path, portKindName(p.kind), id.empty() ? "-" : id,
                    p.serialNumber.empty() ? "-" : p.serialNumber,
                    description.empty() ? "-" : description});
  }
  std::array<std::size_t, 5> width{};
  for (const Row& r : rows) {
    for (std::size_t c = 0; c < r.size(); ++c) width[c] = std::max(width[c], r[c].size());
  }
  for (const Row& r : rows) {
    std::string line;
    for (std::size_t c = 0; c + 1 < r.size(); ++c) {
      line += r[c] + std::string(width[c] - r[c].size() + 2, ' ');
    }
    out << line << r.back() << "\n";
  }
}

}  // namespace ballcloth::cli
