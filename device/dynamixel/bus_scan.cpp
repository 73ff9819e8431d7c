#include "device/dynamixel/bus_scan.h"

#include <algorithm>
#include <array>
#include <map>

#include "device/dynamixel/packet.h"
#include "device/dynamixel/packet_parser.h"
#include "device/dynamixel/servo_models.h"

namespace ballcloth::device::dxl {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kStatusBytes = 14.0;  // a PING's status packet
constexpr double kMsPerIdSlot = 3.0;
constexpr double kLatencyTimerMs = 16.0;

// Listens for the answers to one broadcast PING at baud and adds what it heard to result.
void listen(Transport& transport, int baud, int maxId, ScanResult& result) {
  PacketParser parser(PacketParser::Direction::kStatus);
  std::vector<ParseResult> parsed;
  std::array<std::uint8_t, 512> buffer{};
  std::map<std::uint8_t, int> answers;  // packets per ID
  std::vector<ScannedServo> found;
  int garbledId = -1;
  std::uint64_t garbled = 0;
  const auto deadline = Clock::now() + broadcastPingWait(baud, maxId);
  while (true) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) break;
    const IoResult r = transport.read(buffer, left);
    if (!r.ok()) {
      result.baudsFailed.emplace_back(baud, transport.lastError().message.empty()
                                                ? std::string(toString(r.error))
                                                : transport.lastError().message);
      break;
    }
    if (r.bytes == 0) continue;
    parsed.clear();
    parser.feed(std::span<const std::uint8_t>(buffer.data(), r.bytes), parsed);
    for (const ParseResult& p : parsed) {
      if (!p.ok()) {
        ++garbled;
        if (p.packet.id <= kMaxId) garbledId = p.packet.id;
        continue;
      }
      if (++answers[p.packet.id] > 1) continue;
      ScannedServo s;
      s.id = p.packet.id;
      s.baud = baud;
      if (p.packet.params.size() >= 3) {
        s.modelNumber = static_cast<std::uint16_t>(readLe(std::span(p.packet.params).first(2)));
        s.firmware = p.packet.params[2];
      }
      s.model = modelName(s.modelNumber);
      found.push_back(std::move(s));
    }
  }
  const std::uint64_t noise = parser.stats().discardedBytes + (parser.midPacket() ? 1 : 0);
  std::sort(found.begin(), found.end(),
            [](const ScannedServo& a, const ScannedServo& b) { return a.id < b.id; });
  result.servos.insert(result.servos.end(), found.begin(), found.end());
  for (const auto& [id, count] : answers) {
    if (count > 1) {
      result.collisions.push_back({baud, id,
                                   std::to_string(count) + " status packets for ID " +
                                       std::to_string(id) + " to one broadcast PING"});
    }
  }
  if (garbled > 0 || noise > 0) {
    std::string evidence = "garbled bytes after the broadcast PING (" + std::to_string(garbled) +
                           " packets failing their CRC or stuffing, " + std::to_string(noise) +
                           " bytes outside any packet)";
    if (garbledId >= 0) evidence += ", the last damaged one from ID " + std::to_string(garbledId);
    result.collisions.push_back({baud, garbled > 0 ? garbledId : -1, std::move(evidence)});
  }
}

}  // namespace

std::chrono::milliseconds broadcastPingWait(int baud, int maxId) {
  const double ids = std::clamp(maxId, 0, int{kMaxId}) + 1.0;
  const double byteMs = baud > 0 ? 10000.0 / baud : 0.0;
  const double ms = byteMs * kStatusBytes * ids + kMsPerIdSlot * ids + kLatencyTimerMs;
  return std::chrono::milliseconds(static_cast<long long>(ms + 0.999));
}

ScanResult scanBus(Transport& transport, const ScanOptions& options,
                   const std::function<bool()>& cancel) {
  ScanResult result;
  const auto start = Clock::now();
  for (int baud : options.bauds) {
    if (cancel && cancel()) {
      result.cancelled = true;
      break;
    }
    if (!transport.isOpen()) {
      const TransportStatus opened = transport.open(baud);
      if (!opened.ok()) {
        if (opened.error == TransportError::kBadSettings) {
          result.baudsFailed.emplace_back(baud, opened.message);
          continue;
        }
        result.failure = opened;
        break;
      }
    } else if (transport.baud() != baud) {
      const TransportStatus set = transport.setBaud(baud);
      if (!set.ok()) {
        result.baudsFailed.emplace_back(baud, set.message);
        continue;
      }
    }
    result.baudsTried.push_back(baud);
    transport.flushInput();
    const Bytes ping = pingPacket(kBroadcastId);
    const IoResult w = transport.write(ping);
    if (!w.ok()) {
      result.failure = transport.lastError();
      if (result.failure.ok()) result.failure = {w.error, toString(w.error)};
      break;
    }
    listen(transport, baud, options.maxId, result);
  }
  result.elapsedS = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

}  // namespace ballcloth::device::dxl
