#include "device/dynamixel/packet.h"

#include <stdexcept>
#include <string>

#include "device/dynamixel/crc.h"

namespace ballcloth::device::dxl {
namespace {

bool endsWithHeaderPattern(const Bytes& out) {
  const std::size_t n = out.size();
  return n >= 3 && out[n - 3] == 0xFF && out[n - 2] == 0xFF && out[n - 1] == 0xFD;
}

}  // namespace

bool isKnownInstruction(std::uint8_t code) {
  switch (code) {
    case instruction::kPing:
    case instruction::kRead:
    case instruction::kWrite:
    case instruction::kRegWrite:
    case instruction::kAction:
    case instruction::kFactoryReset:
    case instruction::kReboot:
    case instruction::kClear:
    case instruction::kSyncRead:
    case instruction::kSyncWrite:
    case instruction::kBulkRead:
    case instruction::kBulkWrite:
      return true;
    default:
      return false;
  }
}

Bytes stuff(std::span<const std::uint8_t> region) {
  Bytes out;
  out.reserve(region.size() + region.size() / 3 + 1);
  for (std::uint8_t b : region) {
    out.push_back(b);
    // A stuffing FD can never be the start of a new pattern (it follows FF FD, not FF FF), so
    // checking the output is the same as checking the input.
    if (endsWithHeaderPattern(out)) out.push_back(0xFD);
  }
  return out;
}

bool unstuff(std::span<const std::uint8_t> region, Bytes& out) {
  out.clear();
  out.reserve(region.size());
  for (std::size_t i = 0; i < region.size(); ++i) {
    out.push_back(region[i]);
    if (endsWithHeaderPattern(out)) {
      if (i + 1 >= region.size() || region[i + 1] != 0xFD) return false;
      ++i;  // skip the stuffing byte
    }
  }
  return true;
}

void appendLe(Bytes& out, std::uint32_t value, std::size_t size) {
  for (std::size_t i = 0; i < size; ++i) out.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
}

std::uint32_t readLe(std::span<const std::uint8_t> bytes) {
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < bytes.size() && i < 4; ++i) {
    value |= static_cast<std::uint32_t>(bytes[i]) << (8 * i);
  }
  return value;
}

Bytes buildPacket(std::uint8_t id, std::span<const std::uint8_t> body) {
  const Bytes stuffed = stuff(body);
  const std::size_t length = stuffed.size() + 2;
  if (length > kMaxLength) {
    throw std::length_error("Dynamixel packet too long: LEN " + std::to_string(length) +
                            " exceeds " + std::to_string(kMaxLength));
  }
  Bytes packet{0xFF, 0xFF, 0xFD, 0x00, id};
  packet.reserve(kHeaderSize + length);
  appendLe(packet, static_cast<std::uint32_t>(length), 2);
  packet.insert(packet.end(), stuffed.begin(), stuffed.end());
  appendLe(packet, crc16(packet), 2);
  return packet;
}

Bytes buildInstruction(std::uint8_t id, std::uint8_t inst, std::span<const std::uint8_t> params) {
  Bytes body;
  body.reserve(params.size() + 1);
  body.push_back(inst);
  body.insert(body.end(), params.begin(), params.end());
  return buildPacket(id, body);
}

Bytes buildStatus(std::uint8_t id, std::uint8_t error, std::span<const std::uint8_t> params) {
  Bytes body;
  body.reserve(params.size() + 2);
  body.push_back(instruction::kStatus);
  body.push_back(error);
  body.insert(body.end(), params.begin(), params.end());
  return buildPacket(id, body);
}

Bytes pingPacket(std::uint8_t id) { return buildInstruction(id, instruction::kPing, {}); }

Bytes readPacket(std::uint8_t id, std::uint16_t address, std::uint16_t length) {
  Bytes params;
  appendLe(params, address, 2);
  appendLe(params, length, 2);
  return buildInstruction(id, instruction::kRead, params);
}

Bytes writePacket(std::uint8_t id, std::uint16_t address, std::span<const std::uint8_t> data) {
  Bytes params;
  appendLe(params, address, 2);
  params.insert(params.end(), data.begin(), data.end());
  return buildInstruction(id, instruction::kWrite, params);
}

Bytes rebootPacket(std::uint8_t id) { return buildInstruction(id, instruction::kReboot, {}); }

Bytes syncReadPacket(std::uint16_t address, std::uint16_t length,
                     std::span<const std::uint8_t> ids) {
  Bytes params;
  appendLe(params, address, 2);
  appendLe(params, length, 2);
  params.insert(params.end(), ids.begin(), ids.end());
  return buildInstruction(kBroadcastId, instruction::kSyncRead, params);
}

Bytes syncWritePacket(std::uint16_t address, std::uint16_t length,
                      std::span<const SyncWriteEntry> entries) {
  Bytes params;
  appendLe(params, address, 2);
  appendLe(params, length, 2);
  for (const SyncWriteEntry& e : entries) {
    if (e.data.size() != length) {
      throw std::invalid_argument("SYNC WRITE entry for id " + std::to_string(e.id) + " has " +
                                  std::to_string(e.data.size()) + " bytes, expected " +
                                  std::to_string(length));
    }
    params.push_back(e.id);
    params.insert(params.end(), e.data.begin(), e.data.end());
  }
  return buildInstruction(kBroadcastId, instruction::kSyncWrite, params);
}

}  // namespace ballcloth::device::dxl
