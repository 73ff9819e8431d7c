// CRC-16 of Dynamixel Protocol 2.0 (docs/hardware.md 3.2): polynomial 0x8005, initial value 0, not
// reflected, no final xor (CRC-16/BUYPASS), over header..last param after stuffing, sent low byte
// first.
#pragma once

#include <cstdint>
#include <span>

namespace ballcloth::device::dxl {

// Continues a CRC over bytes; pass the previous result as crc to checksum a buffer in pieces.
std::uint16_t crc16(std::span<const std::uint8_t> bytes, std::uint16_t crc = 0);

}  // namespace ballcloth::device::dxl
