// Picks the Transport for a path: a pseudo-terminal (/dev/pts/N, or a symlink that resolves to one,
// as ballcloth-sim creates) gets a PtyTransport; anything else a SerialPortTransport.
#pragma once

#include <memory>
#include <string>

#include "device/transport/transport.h"

namespace ballcloth::device {

// True when path (after resolving symlinks) is a Unix98 pseudo-terminal slave.
bool isPseudoTerminal(const std::string& path);

// Makes, but does not open, the right transport for path.
std::unique_ptr<Transport> makeTransport(const std::string& path);

}  // namespace ballcloth::device
