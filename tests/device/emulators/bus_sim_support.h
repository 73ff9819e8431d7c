// Helpers the emulated-bus tests share: little-endian register values and the status packets the
// bus sent back, each of which must be well-formed.
#pragma once

#include <gtest/gtest.h>

#include "device/dynamixel/packet.h"
#include "device/dynamixel/packet_parser.h"

namespace ballcloth::device::testing {

inline dxl::Bytes le(std::uint32_t v, std::size_t n) {
  dxl::Bytes b;
  dxl::appendLe(b, v, n);
  return b;
}

inline std::vector<dxl::Packet> statuses(const dxl::Bytes& bytes) {
  dxl::PacketParser parser(dxl::PacketParser::Direction::kStatus);
  std::vector<dxl::Packet> out;
  for (const auto& r : parser.feed(bytes)) {
    EXPECT_TRUE(r.ok());
    out.push_back(r.packet);
  }
  EXPECT_EQ(parser.buffered(), 0u);
  return out;
}

}  // namespace ballcloth::device::testing
