// Dynamixel Protocol 2.0 packets (docs/hardware.md 3): constants, byte stuffing and builders for
// instruction packets (what a bus master sends) and status packets (what a servo answers; used by
// ballcloth-sim and the tests).
//
//   instruction: FF FF FD 00 | ID | LEN_L LEN_H | INST | params       | CRC_L CRC_H
//   status:      FF FF FD 00 | ID | LEN_L LEN_H | 55   | ERR | params | CRC_L CRC_H
//
// LEN = stuffed length of INST..params + 2 (CRC). Stuffing: inside INST..params every FF FF FD is
// followed by an extra FD, so that a header can never appear inside a packet.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace ballcloth::device::dxl {

using Bytes = std::vector<std::uint8_t>;

inline constexpr std::uint8_t kBroadcastId = 0xFE;
inline constexpr std::uint8_t kMaxId = 252;
inline constexpr std::uint16_t kMaxLength = 1024;  // longest LEN a robust receiver accepts
inline constexpr std::size_t kHeaderSize = 7;      // FF FF FD 00 ID LEN_L LEN_H

namespace instruction {
inline constexpr std::uint8_t kPing = 0x01;
inline constexpr std::uint8_t kRead = 0x02;
inline constexpr std::uint8_t kWrite = 0x03;
inline constexpr std::uint8_t kRegWrite = 0x04;
inline constexpr std::uint8_t kAction = 0x05;
inline constexpr std::uint8_t kFactoryReset = 0x06;
inline constexpr std::uint8_t kReboot = 0x08;
inline constexpr std::uint8_t kClear = 0x10;
inline constexpr std::uint8_t kStatus = 0x55;
inline constexpr std::uint8_t kSyncRead = 0x82;
inline constexpr std::uint8_t kSyncWrite = 0x83;
inline constexpr std::uint8_t kBulkRead = 0x92;
inline constexpr std::uint8_t kBulkWrite = 0x93;
}  // namespace instruction

// True for the instruction codes above other than kStatus.
bool isKnownInstruction(std::uint8_t code);

// Byte stuffing of an INST..params region and its inverse. unstuff() returns false when region
// holds an FF FF FD that is not followed by the stuffing FD (a sender that did not stuff).
Bytes stuff(std::span<const std::uint8_t> region);
bool unstuff(std::span<const std::uint8_t> region, Bytes& out);

// Little-endian helpers for control-table values of 1, 2 or 4 bytes.
void appendLe(Bytes& out, std::uint32_t value, std::size_t size);
std::uint32_t readLe(std::span<const std::uint8_t> bytes);  // up to 4 bytes

// A complete packet: header, stuffing, LEN and CRC. body is INST followed by params (for a status
// packet: 55, ERR, params). Fails only when the stuffed body is longer than kMaxLength - 2, which
// throws std::length_error: callers never build packets from unchecked sizes.
Bytes buildPacket(std::uint8_t id, std::span<const std::uint8_t> body);
Bytes buildInstruction(std::uint8_t id, std::uint8_t inst, std::span<const std::uint8_t> params);
Bytes buildStatus(std::uint8_t id, std::uint8_t error, std::span<const std::uint8_t> params);

// The instructions the bus client uses.
Bytes pingPacket(std::uint8_t id);
Bytes readPacket(std::uint8_t id, std::uint16_t address, std::uint16_t length);
Bytes writePacket(std::uint8_t id, std::uint16_t address, std::span<const std::uint8_t> data);
Bytes rebootPacket(std::uint8_t id);
Bytes syncReadPacket(std::uint16_t address, std::uint16_t length,
                     std::span<const std::uint8_t> ids);

// One servo's share of a SYNC WRITE; data.size() must equal the SYNC WRITE's length.
struct SyncWriteEntry {
  std::uint8_t id = 0;
  Bytes data;
};
// Throws std::invalid_argument when an entry's data size differs from length.
Bytes syncWritePacket(std::uint16_t address, std::uint16_t length,
                      std::span<const SyncWriteEntry> entries);

}  // namespace ballcloth::device::dxl
