// How a failed open or a lost link is explained to a person: one function shared by the pty and
// the libserialport transports, so "missing", "busy", "permission" and "not a serial device" read
// the same whichever transport met them, and each says what to do.
#pragma once

#include <string>

#include "device/transport/transport.h"

namespace ballcloth::device {

// Classifies an errno from open()/flock()/ioctl() on path into an error and a message.
TransportStatus openFailure(const std::string& path, int errnoValue);

// Checks path before opening: missing -> kNotFound; exists but not a character device ->
// kNotSerialDevice. ok() when it is worth trying to open.
TransportStatus checkPortPath(const std::string& path);

// The message for a link that went away while open.
std::string disconnectedMessage(const std::string& path);

}  // namespace ballcloth::device
