#include "device/dynamixel/crc.h"

#include <gtest/gtest.h>

#include <random>
#include <string_view>

#include "tests/support/hex_support.h"

namespace ballcloth::device::dxl {
namespace {

using test::hex;

// Independent reference: the bit-by-bit definition (MSB first, poly 0x8005, init 0, no xorout).
std::uint16_t crcBitwise(std::span<const std::uint8_t> bytes) {
  std::uint16_t crc = 0;
  for (std::uint8_t b : bytes) {
    crc ^= static_cast<std::uint16_t>(b << 8);
    for (int i = 0; i < 8; ++i) {
      crc = (crc & 0x8000) ? static_cast<std::uint16_t>((crc << 1) ^ 0x8005)
                           : static_cast<std::uint16_t>(crc << 1);
    }
  }
  return crc;
}

TEST(Crc16, StandardCheckValueOfCrc16Buypass) {
  constexpr std::string_view kCheck = "123456789";
  const std::span bytes(reinterpret_cast<const std::uint8_t*>(kCheck.data()), kCheck.size());
  EXPECT_EQ(crc16(bytes), 0xFEE8);
}

TEST(Crc16, KnownAnswerVectorsOfHardwareMd) {
  // The last two bytes of each packet are its CRC, low byte first.
  for (const char* packet :
       {"FF FF FD 00 01 03 00 01 19 4E", "FF FF FD 00 01 07 00 55 00 06 04 26 65 5D",
        "FF FF FD 00 01 07 00 02 84 00 04 00 1D 15", "FF FF FD 00 01 08 00 55 00 A6 00 00 00 8C C0",
        "FF FF FD 00 01 09 00 03 74 00 00 02 00 00 CA 89", "FF FF FD 00 01 04 00 55 00 A1 0C",
        "FF FF FD 00 FE 09 00 82 84 00 04 00 01 02 CE FA"}) {
    const test::Bytes p = hex(packet);
    const std::uint16_t expected = static_cast<std::uint16_t>(p[p.size() - 2] | (p.back() << 8));
    EXPECT_EQ(crc16(std::span(p).first(p.size() - 2)), expected) << packet;
  }
}

TEST(Crc16, MatchesBitwiseDefinitionOnRandomDataAndInPieces) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    test::Bytes data(rng() % 300);
    for (auto& b : data) b = static_cast<std::uint8_t>(rng());
    const std::uint16_t whole = crc16(data);
    EXPECT_EQ(whole, crcBitwise(data));
    const std::size_t cut = data.empty() ? 0 : rng() % data.size();
    EXPECT_EQ(crc16(std::span(data).subspan(cut), crc16(std::span(data).first(cut))), whole);
  }
}

TEST(Crc16, EmptyInputIsInitialValue) { EXPECT_EQ(crc16({}), 0); }

}  // namespace
}  // namespace ballcloth::device::dxl
