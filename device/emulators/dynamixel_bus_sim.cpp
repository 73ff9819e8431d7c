#include "device/emulators/dynamixel_bus_sim.h"

#include <algorithm>

namespace ballcloth::device {
namespace {

using dxl::StatusErrorCode;
namespace inst = dxl::instruction;

std::uint16_t le16(const dxl::Bytes& p, std::size_t at) {
  return static_cast<std::uint16_t>(p[at] | (p[at + 1] << 8));
}

}  // namespace

DynamixelBusSim::DynamixelBusSim(std::span<const std::uint8_t> ids,
                                 std::int32_t initialPositionTicks) {
  std::vector<std::uint8_t> sorted(ids.begin(), ids.end());
  std::sort(sorted.begin(), sorted.end());
  for (std::uint8_t id : sorted) servos_.emplace_back(id, initialPositionTicks);
}

DynamixelServoSim* DynamixelBusSim::servo(std::uint8_t id) {
  for (auto& s : servos_) {
    if (s.id() == id) return &s;
  }
  return nullptr;
}

const DynamixelServoSim* DynamixelBusSim::servo(std::uint8_t id) const {
  return const_cast<DynamixelBusSim*>(this)->servo(id);
}

void DynamixelBusSim::advance(double dtS) {
  for (auto& s : servos_) s.advance(dtS);
}

void DynamixelBusSim::noteTraffic() {
  for (auto& s : servos_) s.noteInstruction();
}

dxl::Bytes DynamixelBusSim::feed(std::span<const std::uint8_t> bytes) {
  dxl::Bytes out;
  parsed_.clear();
  parser_.feed(bytes, parsed_);
  for (const dxl::ParseResult& r : parsed_) {
    if (r.ok()) {
      ++stats_.instructions;
      noteTraffic();
      handle(r.packet, out);
      continue;
    }
    ++stats_.crcErrors;
    // Only a packet whose (possibly damaged) ID names one servo gets the CRC error back; a servo
    // cannot know a corrupted broadcast was meant for it.
    if (r.error == dxl::ParseError::kCrcMismatch && r.packet.id != dxl::kBroadcastId) {
      if (const DynamixelServoSim* s = servo(r.packet.id)) {
        reply(*s, s->refuse(StatusErrorCode::kCrc), out);
      }
    }
  }
  return out;
}

void DynamixelBusSim::reply(const DynamixelServoSim& servo, const ServoStatus& status,
                            dxl::Bytes& out) {
  const dxl::Bytes packet = dxl::buildStatus(servo.id(), status.error, status.params);
  out.insert(out.end(), packet.begin(), packet.end());
  ++stats_.replies;
}

void DynamixelBusSim::handle(const dxl::Packet& packet, dxl::Bytes& out) {
  const bool broadcast = packet.id == dxl::kBroadcastId;
  const dxl::Bytes& p = packet.params;
  if (packet.instruction == inst::kSyncRead || packet.instruction == inst::kSyncWrite) {
    if (broadcast) {
      if (packet.instruction == inst::kSyncRead) {
        handleSyncRead(packet, out);
      } else {
        handleSyncWrite(packet);
      }
    } else if (const DynamixelServoSim* s = servo(packet.id)) {
      reply(*s, s->refuse(StatusErrorCode::kInstruction), out);
    }
    return;
  }
  // Every other instruction is handled by each addressed servo alone; a broadcast one by all of
  // them, in ID order, with replies only to PING.
  for (auto& s : servos_) {
    if (!broadcast && s.id() != packet.id) continue;
    ServoStatus status;
    std::uint8_t levelNeeded = 2;
    switch (packet.instruction) {
      case inst::kPing:
        status = s.ping();
        levelNeeded = 0;
        break;
      case inst::kRead:
        levelNeeded = 1;
        status = p.size() == 4 ? s.read(le16(p, 0), le16(p, 2))
                               : s.refuse(StatusErrorCode::kDataLength);
        break;
      case inst::kWrite:
        status = p.size() >= 3
                     ? s.write(le16(p, 0), std::span<const std::uint8_t>(p).subspan(2))
                     : s.refuse(StatusErrorCode::kDataLength);
        break;
      case inst::kReboot:
        status = p.empty() ? s.reboot() : s.refuse(StatusErrorCode::kDataLength);
        break;
      default:
        status = s.refuse(StatusErrorCode::kInstruction);
        break;
    }
    const bool answers = broadcast ? packet.instruction == inst::kPing
                                   : s.statusReturnLevel() >= levelNeeded;
    if (answers) reply(s, status, out);
    if (!broadcast) break;  // IDs are unique on a working bus; the first match is the servo
  }
}

void DynamixelBusSim::handleSyncRead(const dxl::Packet& packet, dxl::Bytes& out) {
  const dxl::Bytes& p = packet.params;
  if (p.size() < 5) return;  // no reply possible: nobody is addressed
  const std::uint16_t address = le16(p, 0);
  const std::uint16_t length = le16(p, 2);
  std::vector<std::uint8_t> answered;
  for (std::size_t i = 4; i < p.size(); ++i) {
    const std::uint8_t id = p[i];
    if (std::find(answered.begin(), answered.end(), id) != answered.end()) continue;
    answered.push_back(id);
    const DynamixelServoSim* s = servo(id);
    if (s == nullptr) {
      // On a real bus the rest of the chain waits for this servo's turn and then gives up, so the
      // servos listed after a missing one stay silent.
      return;
    }
    if (s->statusReturnLevel() >= 1) reply(*s, s->read(address, length), out);
  }
}

void DynamixelBusSim::handleSyncWrite(const dxl::Packet& packet) {
  const dxl::Bytes& p = packet.params;
  if (p.size() < 4) return;
  const std::uint16_t address = le16(p, 0);
  const std::uint16_t length = le16(p, 2);
  const std::size_t stride = std::size_t{length} + 1;
  if (length == 0 || (p.size() - 4) % stride != 0) return;  // malformed: every servo ignores it
  for (std::size_t at = 4; at < p.size(); at += stride) {
    if (DynamixelServoSim* s = servo(p[at])) {
      s->write(address, std::span<const std::uint8_t>(p).subspan(at + 1, length));
    }
  }
}

}  // namespace ballcloth::device
