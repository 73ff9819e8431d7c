// WitMotion baud-rate auto-detection through the Transport interface: for each candidate rate,
// switch the open transport to it, discard what arrived before, listen for a short window and
// accept the rate when the FrameParser sees enough checksum-valid frames. At a wrong rate the bytes
// are garbage, so an 8-bit sum passing by chance on several consecutive frames is very unlikely.
#pragma once

#include <chrono>
#include <span>
#include <string>

#include "device/common/clock.h"
#include "device/transport/transport.h"

namespace ballcloth::device::wit {

struct BaudDetectOptions {
  std::chrono::milliseconds listenPerRate{400};  // a 10 Hz device sends 3 frames a burst in 100 ms
  int framesNeeded = 3;
  // The clock the listening windows are timed on (not owned; it must outlive the call); the steady
  // clock when null. The transport's read timeouts bound each wait either way.
  const Clock* clock = nullptr;
};

struct BaudDetectResult {
  int baud = 0;        // 0 when nothing matched
  int framesSeen = 0;  // at the detected rate
  std::string error;   // set when baud == 0: which rates were tried and what to check
  bool ok() const { return baud != 0; }
};

// transport must be open. On success it is left at the detected rate; on failure at the first rate
// tried. rates empty means commonBauds().
BaudDetectResult detectBaud(Transport& transport, std::span<const int> rates = {},
                            const BaudDetectOptions& options = {});

}  // namespace ballcloth::device::wit
