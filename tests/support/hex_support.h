// Test helpers shared by the transport, Dynamixel and WitMotion suites: byte vectors written as
// the hex strings of docs/hardware.md ("FF FF FD 00 ...").
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ballcloth::device::test {

using Bytes = std::vector<std::uint8_t>;

// Parses whitespace-separated hex byte pairs; throws std::invalid_argument on anything else.
Bytes hex(std::string_view text);
// "FF FF FD 00", for failure messages.
std::string toHex(std::span<const std::uint8_t> bytes);
Bytes concat(std::initializer_list<Bytes> parts);

}  // namespace ballcloth::device::test
