// The Dynamixel models a scan may meet, by the model number a PING returns (ROBOTIS e-Manual,
// each model's "Model Number"). ballcloth drives only the XM430-W210 (1030); the others are named
// so that a person who finds one on the bus knows what it is.
#pragma once

#include <cstdint>
#include <string>

namespace ballcloth::device::dxl {

// "XM430-W210" for 1030; "unknown model 1234" for a number not in the table.
std::string modelName(std::uint16_t modelNumber);
// True when the table has the number.
bool isKnownModel(std::uint16_t modelNumber);

}  // namespace ballcloth::device::dxl
