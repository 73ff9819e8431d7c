#include "device/emulators/dynamixel_bus_sim.h"

#include <algorithm>
#include <numeric>

namespace ballcloth::device {
namespace {

using dxl::StatusErrorCode;
namespace inst = dxl::instruction;

std::uint16_t le16(const dxl::Bytes& p, std::size_t at) {
  return static_cast<std::uint16_t>(p[at] | (p[at + 1] << 8));
}

constexpr double kBitsPerByte = 10.0;  // 8N1: start, 8 data, stop

}  // namespace

DynamixelBusSim::DynamixelBusSim(std::span<const std::uint8_t> ids,
                                 std::int32_t initialPositionTicks, int servoBaud) {
  std::vector<std::uint8_t> sorted(ids.begin(), ids.end());
  std::sort(sorted.begin(), sorted.end());
  for (std::uint8_t id : sorted) {
    servos_.emplace_back(id, initialPositionTicks);
    servos_.back().setBaud(servoBaud);
  }
}

bool DynamixelBusSim::hears(const DynamixelServoSim& servo) const {
  return servo.listenBaud() == hostBaud_;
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

DynamixelServoSim* DynamixelBusSim::listener(std::uint8_t id) {
  for (auto& s : servos_) {
    if (s.id() == id && hears(s)) return &s;
  }
  return nullptr;
}

void DynamixelBusSim::advance(double dtS) {
  for (auto& s : servos_) s.advance(dtS);
}

void DynamixelBusSim::noteTraffic() {
  for (auto& s : servos_) s.noteInstruction();
}

dxl::Bytes DynamixelBusSim::feed(std::span<const std::uint8_t> bytes) {
  dxl::Bytes out;
  for (const BusReply& r : feedTimed(bytes)) out.insert(out.end(), r.bytes.begin(), r.bytes.end());
  return out;
}

std::vector<BusReply> DynamixelBusSim::feedTimed(std::span<const std::uint8_t> bytes) {
  std::vector<Pending> pending;
  parsed_.clear();
  parser_.feed(bytes, parsed_);
  for (const dxl::ParseResult& r : parsed_) {
    if (r.ok()) {
      ++stats_.instructions;
      noteTraffic();
      handle(r.packet, pending);
      continue;
    }
    ++stats_.crcErrors;
    // Only a packet whose (possibly damaged) ID names one servo gets the CRC error back; a servo
    // cannot know a corrupted broadcast was meant for it.
    if (r.error == dxl::ParseError::kCrcMismatch && r.packet.id != dxl::kBroadcastId) {
      if (const DynamixelServoSim* s = listener(r.packet.id)) {
        reply(r.packet.id, *s, s->refuse(StatusErrorCode::kCrc), pending);
      }
    }
  }
  // Each status waits for its servo's return delay and for the line to be free of the one before.
  std::vector<BusReply> out;
  double lineFreeS = 0.0;
  const double byteS = hostBaud_ > 0 ? kBitsPerByte / hostBaud_ : 0.0;
  for (Pending& p : pending) {
    BusReply r;
    r.delayS = std::max(lineFreeS, p.returnDelayS);
    r.bytes = dxl::buildStatus(p.id, p.status.error, p.status.params);
    lineFreeS = r.delayS + byteS * static_cast<double>(r.bytes.size());
    out.push_back(std::move(r));
  }
  return out;
}

void DynamixelBusSim::reply(std::uint8_t id, const DynamixelServoSim& servo, ServoStatus status,
                            std::vector<Pending>& out) {
  out.push_back(Pending{id, servo.returnDelayS(), std::move(status)});
  ++stats_.replies;
}

ServoStatus DynamixelBusSim::execute(DynamixelServoSim& s, const dxl::Packet& packet,
                                     std::uint8_t& levelNeeded) {
  const dxl::Bytes& p = packet.params;
  levelNeeded = 2;
  switch (packet.instruction) {
    case inst::kPing:
      levelNeeded = 0;
      return p.empty() ? s.ping() : s.refuse(StatusErrorCode::kDataLength);
    case inst::kRead:
      levelNeeded = 1;
      return p.size() == 4 ? s.read(le16(p, 0), le16(p, 2))
                           : s.refuse(StatusErrorCode::kDataLength);
    case inst::kWrite:
      return p.size() >= 3 ? s.write(le16(p, 0), std::span<const std::uint8_t>(p).subspan(2))
                           : s.refuse(StatusErrorCode::kDataLength);
    case inst::kRegWrite:
      return p.size() >= 3
                 ? s.registerWrite(le16(p, 0), std::span<const std::uint8_t>(p).subspan(2))
                 : s.refuse(StatusErrorCode::kDataLength);
    case inst::kAction:
      return p.empty() ? s.action() : s.refuse(StatusErrorCode::kDataLength);
    case inst::kReboot:
      return p.empty() ? s.reboot() : s.refuse(StatusErrorCode::kDataLength);
    case inst::kFactoryReset:
      if (p.size() != 1) return s.refuse(StatusErrorCode::kDataLength);
      if (packet.id == dxl::kBroadcastId && p[0] == DynamixelServoSim::kResetAll) return {};
      return s.factoryReset(p[0]);
    default:
      return s.refuse(StatusErrorCode::kInstruction);
  }
}

void DynamixelBusSim::handle(const dxl::Packet& packet, std::vector<Pending>& out) {
  const bool broadcast = packet.id == dxl::kBroadcastId;
  const bool heard = std::any_of(servos_.begin(), servos_.end(),
                                 [this](const DynamixelServoSim& s) { return hears(s); });
  if (!heard) {
    ++stats_.unheard;
    return;
  }
  switch (packet.instruction) {
    case inst::kSyncRead:
    case inst::kSyncWrite:
    case inst::kBulkRead:
    case inst::kBulkWrite:
      if (broadcast) {
        if (packet.instruction == inst::kSyncRead) handleSyncRead(packet, out);
        if (packet.instruction == inst::kSyncWrite) handleSyncWrite(packet);
        if (packet.instruction == inst::kBulkRead) handleBulkRead(packet, out);
        if (packet.instruction == inst::kBulkWrite) handleBulkWrite(packet);
      } else if (const DynamixelServoSim* s = listener(packet.id)) {
        reply(packet.id, *s, s->refuse(StatusErrorCode::kInstruction), out);
      }
      return;
    default:
      break;
  }
  // Every other instruction is handled by each addressed servo alone; a broadcast one by all of
  // them, in ascending ID order, with replies only to PING.
  std::vector<std::size_t> order(servos_.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [this](std::size_t a, std::size_t b) {
    return servos_[a].id() < servos_[b].id();
  });
  for (std::size_t index : order) {
    DynamixelServoSim& s = servos_[index];
    if (!hears(s) || (!broadcast && s.id() != packet.id)) continue;
    const std::uint8_t addressed = s.id();
    std::uint8_t levelNeeded = 2;
    ServoStatus status = execute(s, packet, levelNeeded);
    const bool answers = broadcast ? packet.instruction == inst::kPing
                                   : s.statusReturnLevel() >= levelNeeded;
    if (answers) reply(addressed, s, std::move(status), out);
  }
}

void DynamixelBusSim::handleSyncRead(const dxl::Packet& packet, std::vector<Pending>& out) {
  const dxl::Bytes& p = packet.params;
  if (p.size() < 5) return;  // no reply possible: nobody is addressed
  const std::uint16_t address = le16(p, 0);
  const std::uint16_t length = le16(p, 2);
  std::vector<std::uint8_t> answered;
  for (std::size_t i = 4; i < p.size(); ++i) {
    const std::uint8_t id = p[i];
    if (std::find(answered.begin(), answered.end(), id) != answered.end()) continue;
    answered.push_back(id);
    const DynamixelServoSim* s = listener(id);
    if (s == nullptr) {
      // On a real bus the rest of the chain waits for this servo's turn and then gives up, so the
      // servos listed after a missing one stay silent.
      return;
    }
    if (s->statusReturnLevel() >= 1) reply(id, *s, s->read(address, length), out);
  }
}

void DynamixelBusSim::handleBulkRead(const dxl::Packet& packet, std::vector<Pending>& out) {
  // ID, address (2), length (2) per servo; a malformed list is ignored by every servo.
  const dxl::Bytes& p = packet.params;
  constexpr std::size_t kStride = 5;
  if (p.empty() || p.size() % kStride != 0) return;
  std::vector<std::uint8_t> answered;
  for (std::size_t at = 0; at < p.size(); at += kStride) {
    const std::uint8_t id = p[at];
    if (std::find(answered.begin(), answered.end(), id) != answered.end()) continue;
    answered.push_back(id);
    const DynamixelServoSim* s = listener(id);
    if (s == nullptr) return;  // the chain stops at a missing servo, as in SYNC READ
    if (s->statusReturnLevel() >= 1) reply(id, *s, s->read(le16(p, at + 1), le16(p, at + 3)), out);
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
    if (DynamixelServoSim* s = listener(p[at])) {
      s->write(address, std::span<const std::uint8_t>(p).subspan(at + 1, length));
    }
  }
}

void DynamixelBusSim::handleBulkWrite(const dxl::Packet& packet) {
  // ID, address (2), length (2), data (length) per servo, each its own register range.
  const dxl::Bytes& p = packet.params;
  struct Entry {
    std::uint8_t id;
    std::uint16_t address;
    std::size_t at;
    std::uint16_t length;
  };
  std::vector<Entry> entries;
  for (std::size_t at = 0; at < p.size();) {
    if (p.size() - at < 5) return;  // malformed: every servo ignores it
    const std::uint16_t length = le16(p, at + 3);
    if (length == 0 || p.size() - at - 5 < length) return;
    entries.push_back({p[at], le16(p, at + 1), at + 5, length});
    at += 5 + std::size_t{length};
  }
  for (const Entry& e : entries) {
    if (DynamixelServoSim* s = listener(e.id)) {
      s->write(e.address, std::span<const std::uint8_t>(p).subspan(e.at, e.length));
    }
  }
}

}  // namespace ballcloth::device
