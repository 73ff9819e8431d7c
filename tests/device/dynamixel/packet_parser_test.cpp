#include "device/dynamixel/packet_parser.h"

#include <gtest/gtest.h>

#include <random>

#include "device/dynamixel/crc.h"
#include "tests/support/hex_support.h"

namespace ballcloth::device::dxl {
namespace {

using test::concat;
using test::hex;
using test::toHex;

const Bytes kPingReply = hex("FF FF FD 00 01 07 00 55 00 06 04 26 65 5D");
const Bytes kReadReply = hex("FF FF FD 00 01 08 00 55 00 A6 00 00 00 8C C0");
const Bytes kWriteReply = hex("FF FF FD 00 01 04 00 55 00 A1 0C");

std::vector<ParseResult> feedBytewise(PacketParser& parser, const Bytes& bytes) {
  std::vector<ParseResult> out;
  for (std::uint8_t b : bytes) parser.feed(std::span(&b, 1), out);
  return out;
}

TEST(PacketParser, PingReplyOfHardwareMd) {
  PacketParser parser;
  const auto results = parser.feed(kPingReply);
  ASSERT_EQ(results.size(), 1u);
  ASSERT_TRUE(results[0].ok());
  EXPECT_EQ(results[0].packet.id, 1);
  EXPECT_EQ(results[0].packet.instruction, instruction::kStatus);
  EXPECT_EQ(results[0].packet.error, 0);
  EXPECT_EQ(toHex(results[0].packet.params), "06 04 26");  // model 1030, firmware 38
  EXPECT_EQ(readLe(std::span(results[0].packet.params).first(2)), 1030u);
  EXPECT_EQ(results[0].packet.params[2], 38);
}

TEST(PacketParser, ReadAndWriteRepliesOfHardwareMd) {
  PacketParser parser;
  const auto results = parser.feed(concat({kReadReply, kWriteReply}));
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(readLe(results[0].packet.params), 166u);
  EXPECT_TRUE(results[1].ok());
  EXPECT_TRUE(results[1].packet.params.empty());
  EXPECT_EQ(parser.stats().packets, 2u);
  EXPECT_EQ(parser.buffered(), 0u);
}

TEST(PacketParser, OneByteAtATimeGivesTheSamePackets) {
  PacketParser parser;
  const auto results = feedBytewise(parser, concat({kPingReply, kReadReply, kWriteReply}));
  ASSERT_EQ(results.size(), 3u);
  EXPECT_EQ(toHex(results[0].packet.params), "06 04 26");
  EXPECT_EQ(readLe(results[1].packet.params), 166u);
  EXPECT_TRUE(results[2].packet.params.empty());
}

TEST(PacketParser, EverySplitOfTwoPacketsParsesTheSame) {
  const Bytes stream = concat({kReadReply, kPingReply});
  for (std::size_t cut = 0; cut <= stream.size(); ++cut) {
    PacketParser parser;
    auto results = parser.feed(std::span(stream).first(cut));
    const auto rest = parser.feed(std::span(stream).subspan(cut));
    results.insert(results.end(), rest.begin(), rest.end());
    ASSERT_EQ(results.size(), 2u) << "cut at " << cut;
    EXPECT_EQ(readLe(results[0].packet.params), 166u);
    EXPECT_EQ(toHex(results[1].packet.params), "06 04 26");
  }
}

TEST(PacketParser, GarbageBeforeAndBetweenPacketsIsSkipped) {
  PacketParser parser;
  // Garbage includes partial headers (FF, FF FF, FF FF FD 01) that must not swallow the packets.
  const Bytes garbage1 = hex("00 13 FF 42 FF FF 7E");
  const Bytes garbage2 = hex("FF FF FD 01 FF FF FF");
  const auto results = parser.feed(concat({garbage1, kPingReply, garbage2, kReadReply}));
  ASSERT_EQ(results.size(), 2u);
  EXPECT_TRUE(results[0].ok());
  EXPECT_TRUE(results[1].ok());
  EXPECT_EQ(readLe(results[1].packet.params), 166u);
  EXPECT_EQ(parser.stats().rejectedHeaders, 1u);  // FF FF FD 01: reserved byte not 0
  EXPECT_EQ(parser.stats().discardedBytes, garbage1.size() + garbage2.size());
}

TEST(PacketParser, WrongCrcIsReportedAndTheNextPacketStillParses) {
  PacketParser parser;
  Bytes bad = kReadReply;
  bad[9] ^= 0x01;  // corrupt a param byte, CRC now wrong
  const auto results = parser.feed(concat({bad, kWriteReply}));
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[0].error, ParseError::kCrcMismatch);
  EXPECT_EQ(results[0].packet.id, 1);
  EXPECT_TRUE(results[1].ok());
  EXPECT_EQ(parser.stats().crcErrors, 1u);
}

TEST(PacketParser, RealPacketHiddenBehindFalseHeaderIsFound) {
  // A plausible header whose LEN swallows the following real packet: the CRC fails, the parser
  // restarts one byte later and finds the real packet.
  const Bytes fake = hex("FF FF FD 00 01 10 00 55 00");
  PacketParser parser;
  const auto results = parser.feed(concat({fake, kPingReply, hex("00 00 00 00 00 00 00 00")}));
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[0].error, ParseError::kCrcMismatch);
  ASSERT_TRUE(results[1].ok());
  EXPECT_EQ(toHex(results[1].packet.params), "06 04 26");
}

TEST(PacketParser, ImpossibleHeadersAreRejectedByDroppingOneByte) {
  const char* impossible[] = {
      "FF FF FD 01 01 04 00 55 00 A1 0C",  // reserved byte not 0
      "FF FF FD 00 FD 04 00 55 00 A1 0C",  // ID 253 > 252
      "FF FF FD 00 FE 04 00 55 00 A1 0C",  // broadcast id in a status
      "FF FF FD 00 01 01 04 55 00 A1 0C",  // LEN 1025 > 1024
      "FF FF FD 00 01 03 00 55 00 A1 0C",  // LEN 3 < 4 for a status
      "FF FF FD 00 01 04 00 02 00 A1 0C",  // instruction 02 is not a status
  };
  for (const char* h : impossible) {
    PacketParser parser;
    const auto results = parser.feed(concat({hex(h), kWriteReply}));
    ASSERT_EQ(results.size(), 1u) << h;
    EXPECT_TRUE(results[0].ok()) << h;
    EXPECT_GE(parser.stats().rejectedHeaders, 1u) << h;
  }
}

TEST(PacketParser, TruncatedPacketWaitsThenResetDropsIt) {
  PacketParser parser;
  const auto none = parser.feed(std::span(kReadReply).first(9));
  EXPECT_TRUE(none.empty());
  EXPECT_TRUE(parser.midPacket());
  EXPECT_EQ(parser.buffered(), 9u);
  parser.reset();  // the caller's timeout expired
  EXPECT_FALSE(parser.midPacket());
  const auto results = parser.feed(kWriteReply);
  ASSERT_EQ(results.size(), 1u);
  EXPECT_TRUE(results[0].ok());
}

TEST(PacketParser, UnstuffsParamsOfStatusPacket) {
  const Bytes params = hex("FF FF FD 00 FF FF FD");
  const Bytes packet = buildStatus(2, 0, params);
  PacketParser parser;
  const auto results = feedBytewise(parser, packet);
  ASSERT_EQ(results.size(), 1u);
  ASSERT_TRUE(results[0].ok());
  EXPECT_EQ(results[0].packet.params, params);
  EXPECT_EQ(results[0].packet.id, 2);
}

TEST(PacketParser, UnstuffedHeaderPatternInsidePacketIsAStuffingError) {
  // A hand-made status whose params hold FF FF FD 01 without the stuffing FD, with a correct CRC
  // (LEN 0A: body 55 00 FF FF FD 01 02 03 plus CRC).
  Bytes p = hex("FF FF FD 00 01 0A 00 55 00 FF FF FD 01 02 03");
  appendLe(p, crc16(p), 2);
  PacketParser parser;
  const auto results = parser.feed(concat({p, kWriteReply}));
  ASSERT_GE(results.size(), 2u);
  EXPECT_EQ(results[0].error, ParseError::kBadStuffing);
  EXPECT_TRUE(results.back().ok());
  EXPECT_EQ(parser.stats().stuffingErrors, 1u);
}

TEST(PacketParser, InstructionDirectionParsesRequestsAndBroadcast) {
  PacketParser parser(PacketParser::Direction::kInstruction);
  const auto results =
      parser.feed(concat({hex("FF FF FD 00 01 03 00 01 19 4E"),
                          kPingReply,  // a status: impossible here, skipped
                          hex("FF FF FD 00 FE 09 00 82 84 00 04 00 01 02 CE FA")}));
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[0].packet.instruction, instruction::kPing);
  EXPECT_EQ(results[1].packet.id, kBroadcastId);
  EXPECT_EQ(results[1].packet.instruction, instruction::kSyncRead);
  EXPECT_EQ(toHex(results[1].packet.params), "84 00 04 00 01 02");
}

TEST(PacketParser, RandomNoiseWithEmbeddedPacketsNeverLosesAPacket) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 300; ++trial) {
    Bytes stream;
    int embedded = 0;
    for (int k = 0; k < 5; ++k) {
      // Noise drawn from bytes that look like headers, but never a full plausible header.
      const std::size_t n = rng() % 12;
      for (std::size_t i = 0; i < n; ++i) stream.push_back((rng() % 2) ? 0xFF : rng() % 256);
      const Bytes params = {static_cast<std::uint8_t>(rng()), 0xFF, 0xFF, 0xFD};
      const Bytes pkt = buildStatus(static_cast<std::uint8_t>(1 + rng() % 200), 0, params);
      stream.insert(stream.end(), pkt.begin(), pkt.end());
      ++embedded;
    }
    PacketParser parser;
    std::vector<ParseResult> results;
    std::size_t i = 0;
    while (i < stream.size()) {
      const std::size_t n = 1 + rng() % 7;
      parser.feed(std::span(stream).subspan(i, std::min(n, stream.size() - i)), results);
      i += n;
    }
    int good = 0;
    for (const auto& r : results) good += r.ok() ? 1 : 0;
    EXPECT_EQ(good, embedded) << "trial " << trial;
  }
}

}  // namespace
}  // namespace ballcloth::device::dxl
