// Every rate the Baud Rate register of a Dynamixel X-series servo offers (control_table.h has the
// codes), slowest first: what the CLI, the simulator and the Servos page accept as a servo's baud.
#pragma once

#include <array>

namespace ballcloth::device::dxl {

inline constexpr std::array<int, 8> kXSeriesBauds{9600,    57600,   115200,  1000000,
                                                 2000000, 3000000, 4000000, 4500000};

}  // namespace ballcloth::device::dxl
