#include "device/transport/port_list.h"

#include <libserialport.h>

#include <cstdio>

namespace ballcloth::device {
namespace {

std::string text(const char* s) { return s ? std::string(s) : std::string(); }

PortKind kindOf(sp_transport t) {
  switch (t) {
    case SP_TRANSPORT_USB:
      return PortKind::kUsb;
    case SP_TRANSPORT_BLUETOOTH:
      return PortKind::kBluetooth;
    case SP_TRANSPORT_NATIVE:
      return PortKind::kNative;
  }
  return PortKind::kUnknown;
}

}  // namespace

std::vector<PortInfo> listPorts() {
  std::vector<PortInfo> ports;
  sp_port** list = nullptr;
  if (sp_list_ports(&list) != SP_OK) return ports;
  for (sp_port** p = list; *p != nullptr; ++p) {
    PortInfo info;
    info.path = text(sp_get_port_name(*p));
    info.description = text(sp_get_port_description(*p));
    info.kind = kindOf(sp_get_port_transport(*p));
    if (info.kind == PortKind::kUsb) {
      int vid = -1;
      int pid = -1;
      if (sp_get_port_usb_vid_pid(*p, &vid, &pid) == SP_OK) {
        info.usbVid = vid;
        info.usbPid = pid;
      }
      info.serialNumber = text(sp_get_port_usb_serial(*p));
      info.manufacturer = text(sp_get_port_usb_manufacturer(*p));
      info.product = text(sp_get_port_usb_product(*p));
    }
    ports.push_back(std::move(info));
  }
  sp_free_port_list(list);
  return ports;
}

std::optional<PortInfo> findSavedPort(const SavedPort& saved, const std::vector<PortInfo>& ports) {
  if (!saved.serialNumber.empty()) {
    for (const PortInfo& p : ports) {
      if (p.serialNumber != saved.serialNumber) continue;
      const bool idKnown = saved.usbVid >= 0 && saved.usbPid >= 0 && p.usbVid >= 0 && p.usbPid >= 0;
      if (idKnown && (p.usbVid != saved.usbVid || p.usbPid != saved.usbPid)) continue;
      return p;
    }
    return std::nullopt;
  }
  for (const PortInfo& p : ports) {
    if (p.path == saved.path) return p;
  }
  return std::nullopt;
}

std::string describe(const PortInfo& port) {
  std::string out;
  switch (port.kind) {
    case PortKind::kUsb: {
      char id[16];
      std::snprintf(id, sizeof id, "%04x:%04x", port.usbVid & 0xFFFF, port.usbPid & 0xFFFF);
      out = std::string("USB ") + (port.usbVid >= 0 ? id : "?:?");
      break;
    }
    case PortKind::kBluetooth:
      out = "Bluetooth";
      break;
    case PortKind::kNative:
      out = "native";
      break;
    case PortKind::kPseudoTerminal:
      out = "pseudo-terminal";
      break;
    case PortKind::kUnknown:
      out = "serial";
      break;
  }
  const std::string& name = !port.product.empty() ? port.product : port.description;
  if (!name.empty()) out += " " + name;
  if (!port.serialNumber.empty()) out += " (serial " + port.serialNumber + ")";
  return out + " at " + port.path;
}

SavedPort toSavedPort(const PortInfo& port) {
  return {port.path, port.serialNumber, port.usbVid, port.usbPid};
}

}  // namespace ballcloth::device
