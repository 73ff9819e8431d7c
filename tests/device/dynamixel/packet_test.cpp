#include "device/dynamixel/packet.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "device/dynamixel/control_table.h"
#include "tests/support/hex_support.h"

namespace ballcloth::device::dxl {
namespace {

using test::hex;
using test::toHex;

TEST(PacketBuilder, PingMatchesHardwareMd) {
  EXPECT_EQ(toHex(pingPacket(1)), "FF FF FD 00 01 03 00 01 19 4E");
}

TEST(PacketBuilder, ReadPresentPositionMatchesHardwareMd) {
  EXPECT_EQ(toHex(readPacket(1, reg::kPresentPosition.address, reg::kPresentPosition.size)),
            "FF FF FD 00 01 07 00 02 84 00 04 00 1D 15");
}

TEST(PacketBuilder, WriteGoalPositionMatchesHardwareMd) {
  Bytes value;
  appendLe(value, 512, 4);
  EXPECT_EQ(toHex(writePacket(1, reg::kGoalPosition.address, value)),
            "FF FF FD 00 01 09 00 03 74 00 00 02 00 00 CA 89");
}

TEST(PacketBuilder, SyncReadMatchesHardwareMd) {
  const std::uint8_t ids[] = {1, 2};
  EXPECT_EQ(toHex(syncReadPacket(reg::kPresentPosition.address, 4, ids)),
            "FF FF FD 00 FE 09 00 82 84 00 04 00 01 02 CE FA");
}

TEST(PacketBuilder, SyncWriteMatchesHardwareMd) {
  std::vector<SyncWriteEntry> entries(2);
  entries[0].id = 1;
  appendLe(entries[0].data, 150, 4);
  entries[1].id = 2;
  appendLe(entries[1].data, 170, 4);
  EXPECT_EQ(toHex(syncWritePacket(reg::kGoalPosition.address, 4, entries)),
            "FF FF FD 00 FE 11 00 83 74 00 04 00 01 96 00 00 00 02 AA 00 00 00 82 87");
}

TEST(PacketBuilder, StatusPacketsMatchHardwareMdReplies) {
  EXPECT_EQ(toHex(buildStatus(1, 0, hex("06 04 26"))), "FF FF FD 00 01 07 00 55 00 06 04 26 65 5D");
  EXPECT_EQ(toHex(buildStatus(1, 0, hex("A6 00 00 00"))),
            "FF FF FD 00 01 08 00 55 00 A6 00 00 00 8C C0");
  EXPECT_EQ(toHex(buildStatus(1, 0, {})), "FF FF FD 00 01 04 00 55 00 A1 0C");
}

TEST(PacketBuilder, SyncWriteRejectsEntryOfWrongSize) {
  const std::vector<SyncWriteEntry> entries{{1, {1, 2, 3}}};
  EXPECT_THROW(syncWritePacket(116, 4, entries), std::invalid_argument);
}

TEST(PacketBuilder, RefusesPacketLongerThanTheReceiverLimit) {
  const Bytes big(kMaxLength, 0x00);
  EXPECT_THROW(buildInstruction(1, instruction::kWrite, big), std::length_error);
  const Bytes fits(kMaxLength - 3, 0x00);  // INST + params + CRC = kMaxLength
  EXPECT_EQ(buildInstruction(1, instruction::kWrite, fits).size(), kHeaderSize + kMaxLength);
}

TEST(Stuffing, InsertsFdAfterEveryHeaderPatternAndLenCountsIt) {
  EXPECT_EQ(toHex(stuff(hex("FF FF FD"))), "FF FF FD FD");
  EXPECT_EQ(toHex(stuff(hex("01 FF FF FD 02 FF FF FD"))), "01 FF FF FD FD 02 FF FF FD FD");
  EXPECT_EQ(toHex(stuff(hex("FF FF FF FD"))), "FF FF FF FD FD");
  EXPECT_EQ(toHex(stuff(hex("FF FD FF FF"))), "FF FD FF FF");
  // WRITE of FF FF FD at address 0x0200: the body 03 00 02 FF FF FD gets one FD: LEN = 7 + 2.
  const Bytes p = writePacket(1, 0x0200, hex("FF FF FD"));
  EXPECT_EQ(toHex(std::span(p).first(p.size() - 2)), "FF FF FD 00 01 09 00 03 00 02 FF FF FD FD");
}

TEST(Stuffing, RoundTripsRandomRegionsRichInHeaderBytes) {
  std::mt19937 rng(11);
  const std::uint8_t alphabet[] = {0xFF, 0xFD, 0x00, 0xFF, 0xFF};
  for (int trial = 0; trial < 2000; ++trial) {
    Bytes region(rng() % 40);
    for (auto& b : region) b = alphabet[rng() % 5];
    const Bytes stuffed = stuff(region);
    // No header pattern survives unstuffed: every FF FF FD is followed by FD.
    for (std::size_t i = 0; i + 2 < stuffed.size(); ++i) {
      if (stuffed[i] == 0xFF && stuffed[i + 1] == 0xFF && stuffed[i + 2] == 0xFD) {
        ASSERT_LT(i + 3, stuffed.size());
        EXPECT_EQ(stuffed[i + 3], 0xFD);
      }
    }
    Bytes back;
    ASSERT_TRUE(unstuff(stuffed, back)) << toHex(region);
    EXPECT_EQ(back, region);
  }
}

TEST(Stuffing, UnstuffRejectsUnstuffedHeaderPattern) {
  Bytes out;
  EXPECT_FALSE(unstuff(hex("01 FF FF FD 02"), out));
  EXPECT_FALSE(unstuff(hex("FF FF FD"), out));
  EXPECT_TRUE(unstuff(hex("FF FF FD FD 02"), out));
  EXPECT_EQ(toHex(out), "FF FF FD 02");
}

TEST(LittleEndian, AppendAndReadBack) {
  Bytes b;
  appendLe(b, 0x12345678, 4);
  appendLe(b, 0xABCD, 2);
  EXPECT_EQ(toHex(b), "78 56 34 12 CD AB");
  EXPECT_EQ(readLe(std::span(b).first(4)), 0x12345678u);
  EXPECT_EQ(readLe(std::span(b).subspan(4)), 0xABCDu);
}

TEST(ControlTable, BaudCodes) {
  EXPECT_EQ(baudFromCode(baud_code::k57600), 57600);
  EXPECT_EQ(baudFromCode(baud_code::k1M), 1000000);
  EXPECT_EQ(baudFromCode(9), -1);
}

}  // namespace
}  // namespace ballcloth::device::dxl
