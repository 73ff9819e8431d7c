// PacketParser: a pure, streaming receiver for Dynamixel Protocol 2.0 packets, fed byte chunks of
// any size (one byte at a time works). It is the receiver of docs/hardware.md 3.6: it searches
// for FF FF FD 00, rejects impossible headers (reserved byte != 0, ID > 252 (broadcast 0xFE is only
// possible for instructions), LEN < minimum or > 1024, an instruction byte that this direction
// cannot carry) by dropping one byte and searching again, waits for the full length, checks the CRC
// over the stuffed bytes and then removes the stuffing. A packet that fails the CRC or the stuffing
// is reported as an error result and the search restarts one byte after its start, so a real packet
// hiding behind a false header is still found.
//
// A bus master parses statuses (Direction::kStatus); a simulated servo parses instructions
// (Direction::kInstruction). The parser does no I/O and knows no time: a caller that waits for a
// reply owns the timeout and calls reset() when it gives up on a truncated packet.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "device/dynamixel/packet.h"

namespace ballcloth::device::dxl {

struct Packet {
  std::uint8_t id = 0;
  std::uint8_t instruction = 0;  // instruction::kStatus for a status packet
  std::uint8_t error = 0;        // status packets only: the ERR byte
  Bytes params;                  // unstuffed; for a status packet without the ERR byte
};

enum class ParseError {
  kNone,
  kCrcMismatch,  // header and length plausible, CRC wrong
  kBadStuffing,  // CRC right, but FF FF FD inside the packet was not stuffed
};

struct ParseResult {
  ParseError error = ParseError::kNone;
  Packet packet;  // complete when error == kNone; id/instruction as received otherwise
  bool ok() const { return error == ParseError::kNone; }
};

struct ParserStats {
  std::uint64_t packets = 0;
  std::uint64_t crcErrors = 0;
  std::uint64_t stuffingErrors = 0;
  std::uint64_t rejectedHeaders = 0;  // FF FF FD seen but the header was impossible
  std::uint64_t discardedBytes = 0;   // bytes skipped while searching for a header
};

class PacketParser {
 public:
  enum class Direction { kStatus, kInstruction };

  explicit PacketParser(Direction direction = Direction::kStatus);

  // Consumes bytes and appends every complete packet or packet error to out, in stream order.
  void feed(std::span<const std::uint8_t> bytes, std::vector<ParseResult>& out);
  std::vector<ParseResult> feed(std::span<const std::uint8_t> bytes);

  // Forgets buffered bytes (after a timeout or a flush), keeps the stats.
  void reset();
  // Bytes held while waiting for the rest of a packet or more header bytes.
  std::size_t buffered() const;
  // True when a plausible header has been seen and the packet is not complete yet.
  bool midPacket() const;
  const ParserStats& stats() const { return stats_; }

 private:
  // Tries to take one packet from buffer_ at start_; returns false when more bytes are needed.
  bool step(std::vector<ParseResult>& out);
  bool headerPlausible(std::size_t at) const;

  Direction direction_;
  Bytes buffer_;
  std::size_t start_ = 0;  // first unconsumed byte of buffer_
  ParserStats stats_;
};

}  // namespace ballcloth::device::dxl
