#include "device/dynamixel/control_table.h"

namespace ballcloth::device::dxl {

int baudFromCode(std::uint8_t code) {
  switch (code) {
    case baud_code::k9600:
      return 9600;
    case baud_code::k57600:
      return 57600;
    case baud_code::k115200:
      return 115200;
    case baud_code::k1M:
      return 1000000;
    case baud_code::k2M:
      return 2000000;
    case baud_code::k3M:
      return 3000000;
    case baud_code::k4M:
      return 4000000;
    case baud_code::k4_5M:
      return 4500000;
    default:
      return -1;
  }
}

int codeFromBaud(int baud) {
  for (std::uint8_t code = 0; code <= baud_code::k4_5M; ++code) {
    if (baudFromCode(code) == baud) return code;
  }
  return -1;
}

}  // namespace ballcloth::device::dxl
