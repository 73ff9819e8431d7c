// The termios speed constants (B57600, B1000000, ...) for bit rates and back, for every rate the
// transports support. PtyTransport sets a terminal's rate by them; the emulators read the rate a
// client set on a pseudo-terminal back from the master side (docs/hardware.md section 2).
#pragma once

#include <termios.h>

#include <optional>

namespace ballcloth::device {

std::optional<speed_t> termiosSpeedFor(int baud);
// The bit rate of a speed constant, or 0 when it is none of the supported ones.
int baudFromTermiosSpeed(speed_t speed);

}  // namespace ballcloth::device
