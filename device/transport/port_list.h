// Serial port discovery: the ports the system has, with USB identity, and finding a saved device
// again after a replug under another name (/dev/ttyUSB0 -> /dev/ttyUSB1) by its serial number.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace ballcloth::device {

enum class PortKind { kUsb, kBluetooth, kNative, kPseudoTerminal, kUnknown };

struct PortInfo {
  std::string path;         // /dev/ttyUSB0
  std::string description;  // libserialport's human description
  PortKind kind = PortKind::kUnknown;
  int usbVid = -1;  // -1 when not USB
  int usbPid = -1;
  std::string serialNumber;  // USB serial number, empty when unknown
  std::string manufacturer;
  std::string product;
};

// The identity saved for a device (in session.json, settings): enough to find it again.
struct SavedPort {
  std::string path;
  std::string serialNumber;  // empty: match by path only
  int usbVid = -1;           // -1: any
  int usbPid = -1;
};

// Lists the serial ports libserialport sees (real ports; pseudo-terminals are not listed).
std::vector<PortInfo> listPorts();

// Pure: the port in ports that is the saved device. A non-empty serial number decides (with VID/PID
// when both sides know them), whatever the path is now; without one, the path must match.
std::optional<PortInfo> findSavedPort(const SavedPort& saved, const std::vector<PortInfo>& ports);

// "USB 0403:6014 FT232H (serial FT6Z3ABC) at /dev/ttyUSB0" and the like, for lists and messages.
std::string describe(const PortInfo& port);

// The SavedPort to remember for port.
SavedPort toSavedPort(const PortInfo& port);

}  // namespace ballcloth::device
