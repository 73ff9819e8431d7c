// The servo side of a Dynamixel Protocol 2.0 bus (docs/hardware.md 3): instruction bytes in, status
// bytes out, for a set of emulated servos (DynamixelServoSim) sharing one half-duplex line. It
// frames with dxl::PacketParser (instruction direction), so garbage, false headers and split
// packets are survived, and answers as the servos on a real bus would:
//   - a packet for an ID nobody has is ignored; PING to broadcast is answered by every servo in
//     ascending ID order;
//   - READ / WRITE / REBOOT to broadcast act on every servo and get no reply;
//   - SYNC READ (broadcast only) is answered by each listed servo in the order the packet lists
//     them, as each one waits for the one before; SYNC WRITE (broadcast only) gets no reply;
//   - Status Return Level decides whether READ (>= 1) and WRITE / REBOOT (2) are answered;
//   - a packet with a bad CRC addressed to one servo is answered with the CRC error; a malformed or
//     unsupported instruction (REG WRITE, ACTION, FACTORY RESET, CLEAR, BULK READ/WRITE, unknown
//     codes) with the Instruction error.
// Replies go out at once: the servos' Return Delay Time is not waited for. Not thread-safe.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "device/dynamixel/packet.h"
#include "device/dynamixel/packet_parser.h"
#include "device/emulators/dynamixel_servo_sim.h"

namespace ballcloth::device {

struct BusSimStats {
  std::uint64_t instructions = 0;  // well-formed instruction packets received
  std::uint64_t crcErrors = 0;
  std::uint64_t replies = 0;       // status packets sent
};

class DynamixelBusSim {
 public:
  // Servos with the given IDs, all at initialPositionTicks.
  explicit DynamixelBusSim(std::span<const std::uint8_t> ids, std::int32_t initialPositionTicks = 2048);

  // Bytes received from the bus master; returns the status bytes the servos send back.
  dxl::Bytes feed(std::span<const std::uint8_t> bytes);
  // Forgets a half-received packet (the line went quiet too long, as a servo's packet timeout does).
  void resetReceiver() { parser_.reset(); }

  // Advances every servo's motion.
  void advance(double dtS);
  // Bytes are on the line: every servo's bus watchdog starts over (as a well-formed packet does).
  void noteTraffic();

  // The servo that currently has id (IDs are writable), or nullptr.
  DynamixelServoSim* servo(std::uint8_t id);
  const DynamixelServoSim* servo(std::uint8_t id) const;
  std::vector<DynamixelServoSim>& servos() { return servos_; }

  const BusSimStats& stats() const { return stats_; }
  const dxl::ParserStats& parserStats() const { return parser_.stats(); }

 private:
  void handle(const dxl::Packet& packet, dxl::Bytes& out);
  void handleSyncRead(const dxl::Packet& packet, dxl::Bytes& out);
  void handleSyncWrite(const dxl::Packet& packet);
  void reply(const DynamixelServoSim& servo, const ServoStatus& status, dxl::Bytes& out);

  std::vector<DynamixelServoSim> servos_;
  dxl::PacketParser parser_{dxl::PacketParser::Direction::kInstruction};
  std::vector<dxl::ParseResult> parsed_;
  BusSimStats stats_;
};

}  // namespace ballcloth::device
