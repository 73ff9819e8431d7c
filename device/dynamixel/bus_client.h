// BusClient: a Dynamixel Protocol 2.0 bus master over a Transport. Each request flushes the input,
// writes one instruction packet and waits for the status packet(s) with a per-attempt timeout,
// retrying on timeout, CRC or stuffing errors and transport hiccups; a servo's own error answer
// (ERR bits 0..6) is final and not retried. Broadcast READ/WRITE, SYNC WRITE and a broadcast REBOOT
// get no reply (docs/hardware.md 3), so nothing is awaited for them. Not thread-safe: one bus, one
// caller at a time (the serial hand's servo thread). The reply timeouts run on the Clock given
// (device/common/clock.h; the steady clock by default), the serial hand's own, so a test that
// drives the hand's time decides when a silent servo has timed out.
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "device/common/clock.h"
#include "device/dynamixel/control_table.h"
#include "device/dynamixel/packet.h"
#include "device/dynamixel/packet_parser.h"
#include "device/transport/transport.h"

namespace ballcloth::device::dxl {

struct BusOptions {
  std::chrono::milliseconds timeout{30};  // per attempt, from the end of the write
  int retries = 2;                        // extra attempts after the first
};

enum class BusError {
  kNone,
  kTimeout,          // no (complete) status packet in time, after all retries
  kCorrupt,          // only CRC/stuffing failures, after all retries
  kTransport,        // the transport failed (closed, unplugged, I/O error)
  kServoError,       // the servo answered with ERR bits 0..6 set
  kBadReply,         // a valid packet that does not answer the request (wrong length)
  kInvalidArgument,  // the request itself is impossible (bad id, empty sync list, ...)
};

const char* toString(BusError error);

struct BusStatus {
  BusError error = BusError::kNone;
  std::uint8_t id = 0;
  std::uint8_t servoError = 0;  // the ERR byte as received (bit 7: hardware alert)
  std::string message;          // for a person; empty when ok
  bool ok() const { return error == BusError::kNone; }
  // The servo flagged a hardware alert; the reply is still valid (ok() may be true).
  bool hardwareAlert() const { return (servoError & 0x80) != 0; }
};

template <typename T>
struct BusResult {
  BusStatus status;
  T value{};
  bool ok() const { return status.ok(); }
};

struct PingReply {
  std::uint8_t id = 0;
  std::uint16_t modelNumber = 0;
  std::uint8_t firmwareVersion = 0;
};

// One servo's answer to a SYNC READ.
struct SyncReadReply {
  std::uint8_t id = 0;
  BusStatus status;
  Bytes data;  // length bytes when status.ok()
};

struct BusStats {
  std::uint64_t requests = 0;
  std::uint64_t retries = 0;
  std::uint64_t timeouts = 0;
  std::uint64_t corruptReplies = 0;
  std::uint64_t strayPackets = 0;  // valid status packets from an id we did not ask
};

class BusClient {
 public:
  explicit BusClient(std::unique_ptr<Transport> transport, BusOptions options = {},
                     std::shared_ptr<Clock> clock = steadyClock());

  Transport& transport() { return *transport_; }
  const BusOptions& options() const { return options_; }
  void setOptions(const BusOptions& options) { options_ = options; }

  BusResult<PingReply> ping(std::uint8_t id);
  BusResult<Bytes> read(std::uint8_t id, std::uint16_t address, std::uint16_t length);
  // Reads a 1-, 2- or 4-byte register as an unsigned little-endian value.
  BusResult<std::uint32_t> read(std::uint8_t id, Register reg);
  // A broadcast write (id 0xFE) gets no reply: ok() then only means it was sent.
  BusStatus write(std::uint8_t id, std::uint16_t address, std::span<const std::uint8_t> data);
  BusStatus write(std::uint8_t id, Register reg, std::uint32_t value);
  // One reply per id, in the order of ids. The whole request is retried while any id is missing or
  // corrupt; the result keeps the best answer seen for each id. status is the first failure.
  BusResult<std::vector<SyncReadReply>> syncRead(std::uint16_t address, std::uint16_t length,
                                                 std::span<const std::uint8_t> ids);
  BusStatus syncWrite(std::uint16_t address, std::uint16_t length,
                      std::span<const SyncWriteEntry> entries);
  // Reboot clears a hardware alert (torque is off afterwards). Broadcast: no reply.
  BusStatus reboot(std::uint8_t id);

  const BusStats& stats() const { return stats_; }

 private:
  // Sends packet and collects one status per id in expectedIds, each with expectedParams bytes of
  // params (-1: any). Retries the request while an id is missing or corrupt. failure is the first
  // failed reply in id order, ok when every id answered well.
  std::vector<SyncReadReply> transact(const Bytes& packet,
                                      std::span<const std::uint8_t> expectedIds, int expectedParams,
                                      BusStatus& failure);
  BusStatus sendOnly(const Bytes& packet, std::uint8_t id);
  BusStatus transportFailure(std::uint8_t id, TransportError error, const char* doing);

  std::unique_ptr<Transport> transport_;
  BusOptions options_;
  std::shared_ptr<Clock> clock_;
  PacketParser parser_{PacketParser::Direction::kStatus};
  BusStats stats_;
};

}  // namespace ballcloth::device::dxl
