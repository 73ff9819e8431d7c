// The servo side of a Dynamixel Protocol 2.0 bus (docs/hardware.md 3): instruction bytes in, status
// bytes out, for a set of emulated servos (DynamixelServoSim) sharing one half-duplex line. It
// frames with dxl::PacketParser (instruction direction), so garbage, false headers and split
// packets are survived, and answers as the servos on a real bus would:
//   - only the servos whose Baud Rate matches the host's bit rate (setHostBaud()) hear a packet; a
//     servo at another rate sees noise and stays silent. A baud change takes effect after the
//     status of the write that made it, so that status still leaves at the old rate;
//   - a packet for an ID nobody has is ignored; PING to broadcast is answered by every servo in
//     ascending ID order;
//   - READ / WRITE / REG WRITE / ACTION / REBOOT / FACTORY RESET to broadcast act on every servo
//     and get no reply (a broadcast FACTORY RESET with option 0xFF is not carried out, as on X
//     series firmware 42 and later, so one packet cannot give every servo ID 1);
//   - SYNC READ and BULK READ (broadcast only) are answered by each listed servo in the order the
//     packet lists them, as each one waits for the one before; SYNC WRITE and BULK WRITE
//     (broadcast only) get no reply;
//   - Status Return Level decides whether READ (>= 1) and the writing instructions (2) are
//     answered;
//   - a status answers from the ID the instruction addressed, so the status of a write that
//     changes the ID still comes from the old one;
//   - two servos with the same ID both answer: two status packets for one ID, one after the other
//     (on a real bus they may also overlap into garbled bytes);
//   - a packet with a bad CRC addressed to one servo is answered with the CRC error; a malformed
//     instruction, CLEAR and codes Protocol 2.0 does not define with the Instruction error.
// Each status leaves after its servo's Return Delay Time and after the status before it has been
// sent at the host's bit rate (BusReply::delayS); feed() ignores the delays. Not thread-safe.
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
  std::uint64_t unheard = 0;       // instructions no servo heard: none listens at the host's baud
};

// One status packet and when it starts, in seconds after the last byte fed.
struct BusReply {
  double delayS = 0.0;
  dxl::Bytes bytes;
};

class DynamixelBusSim {
 public:
  // Servos with the given IDs (a repeated ID gives two servos with it), all at initialPositionTicks
  // and listening at servoBaud. Throws std::invalid_argument for a baud the X series lacks.
  explicit DynamixelBusSim(std::span<const std::uint8_t> ids,
                           std::int32_t initialPositionTicks = 2048,
                           int servoBaud = dxl::kDefaultBaud);

  // The bit rate the bus master's port is set to; a servo hears it only at its own rate.
  void setHostBaud(int baud) { hostBaud_ = baud; }
  int hostBaud() const { return hostBaud_; }

  // Bytes received from the bus master; returns the status bytes the servos send back.
  dxl::Bytes feed(std::span<const std::uint8_t> bytes);
  // The same, each status packet with the time it leaves.
  std::vector<BusReply> feedTimed(std::span<const std::uint8_t> bytes);
  // Forgets a half-received packet (the line went quiet too long, as a servo's packet timeout does).
  void resetReceiver() { parser_.reset(); }

  // Advances every servo's motion.
  void advance(double dtS);
  // Bytes are on the line: every servo's bus watchdog starts over (as a well-formed packet does).
  void noteTraffic();

  // The first servo that currently has id (IDs are writable), or nullptr.
  DynamixelServoSim* servo(std::uint8_t id);
  const DynamixelServoSim* servo(std::uint8_t id) const;
  std::vector<DynamixelServoSim>& servos() { return servos_; }

  const BusSimStats& stats() const { return stats_; }
  const dxl::ParserStats& parserStats() const { return parser_.stats(); }

 private:
  struct Pending {
    std::uint8_t id;
    double returnDelayS;
    ServoStatus status;
  };
  bool hears(const DynamixelServoSim& servo) const;
  // The first servo with id that hears the host, or nullptr.
  DynamixelServoSim* listener(std::uint8_t id);
  void handle(const dxl::Packet& packet, std::vector<Pending>& out);
  void handleSyncRead(const dxl::Packet& packet, std::vector<Pending>& out);
  void handleBulkRead(const dxl::Packet& packet, std::vector<Pending>& out);
  void handleSyncWrite(const dxl::Packet& packet);
  void handleBulkWrite(const dxl::Packet& packet);
  ServoStatus execute(DynamixelServoSim& servo, const dxl::Packet& packet,
                      std::uint8_t& levelNeeded);
  void reply(std::uint8_t id, const DynamixelServoSim& servo, ServoStatus status,
             std::vector<Pending>& out);

  std::vector<DynamixelServoSim> servos_;
  int hostBaud_ = dxl::kDefaultBaud;
  dxl::PacketParser parser_{dxl::PacketParser::Direction::kInstruction};
  std::vector<dxl::ParseResult> parsed_;
  BusSimStats stats_;
};

}  // namespace ballcloth::device
