#include "device/dynamixel/packet_parser.h"

#include <algorithm>

#include "device/dynamixel/crc.h"

namespace ballcloth::device::dxl {
namespace {

constexpr std::uint8_t kHeader[3] = {0xFF, 0xFF, 0xFD};
constexpr std::size_t kIdAt = 4;
constexpr std::size_t kLengthAt = 5;
constexpr std::size_t kInstructionAt = 7;

}  // namespace

PacketParser::PacketParser(Direction direction) : direction_(direction) {}

std::vector<ParseResult> PacketParser::feed(std::span<const std::uint8_t> bytes) {
  std::vector<ParseResult> out;
  feed(bytes, out);
  return out;
}

void PacketParser::feed(std::span<const std::uint8_t> bytes, std::vector<ParseResult>& out) {
  // Compact before growing, so the buffer holds at most one pending packet plus this chunk.
  if (start_ > 0) {
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(start_));
    start_ = 0;
  }
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
  while (step(out)) {
  }
}

void PacketParser::reset() {
  buffer_.clear();
  start_ = 0;
}

std::size_t PacketParser::buffered() const { return buffer_.size() - start_; }

bool PacketParser::midPacket() const {
  return buffered() >= 3 && std::equal(kHeader, kHeader + 3, buffer_.begin() + start_) &&
         headerPlausible(start_);
}

// Checks the header fields that have arrived so far; a partial header is plausible until a field
// proves otherwise.
bool PacketParser::headerPlausible(std::size_t at) const {
  const std::size_t avail = buffer_.size() - at;
  if (avail > 3 && buffer_[at + 3] != 0x00) return false;
  if (avail > kIdAt) {
    const std::uint8_t id = buffer_[at + kIdAt];
    const bool broadcastOk = direction_ == Direction::kInstruction && id == kBroadcastId;
    if (id > kMaxId && !broadcastOk) return false;
  }
  if (avail > kLengthAt + 1) {
    const std::size_t length = buffer_[at + kLengthAt] | (buffer_[at + kLengthAt + 1] << 8);
    const std::size_t minLength = direction_ == Direction::kStatus ? 4 : 3;  // INST (ERR) CRC CRC
    if (length < minLength || length > kMaxLength) return false;
  }
  if (avail > kInstructionAt) {
    const std::uint8_t inst = buffer_[at + kInstructionAt];
    // A servo must see every instruction code but the status's, to answer the ones it does not
    // know with the Instruction error.
    if (direction_ == Direction::kStatus ? inst != instruction::kStatus
                                         : inst == instruction::kStatus) {
      return false;
    }
  }
  return true;
}

bool PacketParser::step(std::vector<ParseResult>& out) {
  // 1. Find the next FF FF FD; keep a trailing FF or FF FF that may be the start of one.
  const std::size_t end = buffer_.size();
  std::size_t p = start_;
  while (p + 3 <= end &&
         !(buffer_[p] == 0xFF && buffer_[p + 1] == 0xFF && buffer_[p + 2] == 0xFD)) {
    ++p;
  }
  if (p + 3 > end) {
    std::size_t keep = 0;
    if (end - start_ >= 1 && buffer_[end - 1] == 0xFF) {
      keep = (end - start_ >= 2 && buffer_[end - 2] == 0xFF) ? 2 : 1;
    }
    stats_.discardedBytes += (end - start_) - keep;
    start_ = end - keep;
    return false;
  }
  stats_.discardedBytes += p - start_;
  start_ = p;

  // 2. Reject an impossible header by dropping one byte.
  if (!headerPlausible(p)) {
    ++stats_.rejectedHeaders;
    ++stats_.discardedBytes;
    ++start_;
    return true;
  }
  if (end - p < kHeaderSize) return false;
  const std::size_t length = buffer_[p + kLengthAt] | (buffer_[p + kLengthAt + 1] << 8);
  const std::size_t total = kHeaderSize + length;
  if (end - p < total) return false;  // wait for the rest (the caller owns the timeout)

  // 3. CRC over the stuffed bytes, then unstuff.
  const std::span<const std::uint8_t> packet(buffer_.data() + p, total);
  const std::uint16_t received =
      static_cast<std::uint16_t>(packet[total - 2] | (packet[total - 1] << 8));
  ParseResult result;
  result.packet.id = packet[kIdAt];
  result.packet.instruction = packet[kInstructionAt];
  if (crc16(packet.first(total - 2)) != received) {
    ++stats_.crcErrors;
    ++stats_.discardedBytes;
    result.error = ParseError::kCrcMismatch;
    out.push_back(std::move(result));
    ++start_;  // a real packet may start inside the damaged one
    return true;
  }
  Bytes body;
  const bool stuffingOk = unstuff(packet.subspan(kInstructionAt, length - 2), body);
  const bool isStatus = direction_ == Direction::kStatus;
  if (!stuffingOk || (isStatus && body.size() < 2)) {
    ++stats_.stuffingErrors;
    ++stats_.discardedBytes;
    result.error = ParseError::kBadStuffing;
    out.push_back(std::move(result));
    ++start_;
    return true;
  }
  const std::size_t paramsFrom = isStatus ? 2 : 1;
  if (isStatus) result.packet.error = body[1];
  result.packet.params.assign(body.begin() + static_cast<std::ptrdiff_t>(paramsFrom), body.end());
  ++stats_.packets;
  out.push_back(std::move(result));
  start_ = p + total;
  return true;
}

}  // namespace ballcloth::device::dxl
