// The servo bus of a command a person runs once (calibrate, servo): each reply gets 100 ms and five
// attempts, 0.5 s in all before "no reply". The bus client's own 30 ms x 3 suits a loop that tries
// again at once; a one-shot command that gave up after 90 ms failed on a loaded machine, where pty
// round trips were measured up to 144 ms beside heavy disk writers (docs/architecture.md section 4)
// and a bench starved of CPU answers later still.
#pragma once

#include <chrono>

#include "device/dynamixel/bus_client.h"

namespace ballcloth::cli {

inline constexpr device::dxl::BusOptions kCommandBusOptions{std::chrono::milliseconds(100), 4};

}  // namespace ballcloth::cli
