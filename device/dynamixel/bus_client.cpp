#include "device/dynamixel/bus_client.h"

#include <algorithm>
#include <array>

#include "device/dynamixel/status_error.h"

namespace ballcloth::device::dxl {
namespace {

std::string servoName(std::uint8_t id) { return "servo " + std::to_string(id); }

BusStatus invalid(std::uint8_t id, std::string message) {
  return {BusError::kInvalidArgument, id, 0, std::move(message)};
}

bool validUnicastId(std::uint8_t id) { return id <= kMaxId; }

}  // namespace

const char* toString(BusError error) {
  switch (error) {
    case BusError::kNone:
      return "ok";
    case BusError::kTimeout:
      return "timeout";
    case BusError::kCorrupt:
      return "corrupt reply";
    case BusError::kTransport:
      return "transport error";
    case BusError::kServoError:
      return "servo error";
    case BusError::kBadReply:
      return "bad reply";
    case BusError::kInvalidArgument:
      return "invalid argument";
  }
  return "unknown";
}

BusClient::BusClient(std::unique_ptr<Transport> transport, BusOptions options,
                     std::shared_ptr<Clock> clock)
    : transport_(std::move(transport)), options_(options), clock_(std::move(clock)) {}

BusStatus BusClient::transportFailure(std::uint8_t id, TransportError error, const char* doing) {
  const TransportStatus last = transport_->lastError();
  std::string message = std::string(doing) + " " + servoName(id) + " on " + transport_->path() +
                        " failed: " + (last.ok() ? toString(error) : last.message);
  return {BusError::kTransport, id, 0, std::move(message)};
}

BusStatus BusClient::sendOnly(const Bytes& packet, std::uint8_t id) {
  ++stats_.requests;
  transport_->flushInput();
  const IoResult w = transport_->write(packet);
  if (!w.ok()) return transportFailure(id, w.error, "writing to");
  return {BusError::kNone, id, 0, {}};
}

std::vector<SyncReadReply> BusClient::transact(const Bytes& packet,
                                               std::span<const std::uint8_t> expectedIds,
                                               int expectedParams, BusStatus& failure) {
  ++stats_.requests;
  std::vector<SyncReadReply> replies(expectedIds.size());
  std::vector<bool> answered(expectedIds.size(), false);
  for (std::size_t i = 0; i < expectedIds.size(); ++i) replies[i].id = expectedIds[i];
  std::vector<ParseResult> results;
  std::array<std::uint8_t, 512> buffer{};
  bool sawCorrupt = false;
  bool sawPartial = false;

  for (int attempt = 0; attempt <= options_.retries; ++attempt) {
    if (attempt > 0) ++stats_.retries;
    transport_->flushInput();
    parser_.reset();
    const IoResult w = transport_->write(packet);
    if (!w.ok()) {
      failure = transportFailure(expectedIds.front(), w.error, "writing to");
      return replies;
    }
    const double deadlineS =
        clock_->nowS() + std::chrono::duration<double>(options_.timeout).count();
    while (std::find(answered.begin(), answered.end(), false) != answered.end()) {
      const auto left = clock_->msUntil(deadlineS);
      if (left.count() <= 0) break;
      const IoResult r = transport_->read(buffer, left);
      if (!r.ok()) {
        failure = transportFailure(expectedIds.front(), r.error, "reading from");
        return replies;
      }
      results.clear();
      parser_.feed(std::span<const std::uint8_t>(buffer.data(), r.bytes), results);
      for (ParseResult& res : results) {
        if (!res.ok()) {
          ++stats_.corruptReplies;
          sawCorrupt = true;
          continue;
        }
        const auto it = std::find(expectedIds.begin(), expectedIds.end(), res.packet.id);
        const auto index = static_cast<std::size_t>(it - expectedIds.begin());
        if (it == expectedIds.end() || answered[index]) {
          ++stats_.strayPackets;
          continue;
        }
        SyncReadReply& reply = replies[index];
        answered[index] = true;
        reply.status = {BusError::kNone, res.packet.id, res.packet.error, {}};
        if (statusErrorCode(res.packet.error) != StatusErrorCode::kNone) {
          reply.status.error = BusError::kServoError;
          reply.status.message =
              servoName(res.packet.id) + ": " + describeStatusError(res.packet.error);
        } else if (expectedParams >= 0 &&
                   res.packet.params.size() != static_cast<std::size_t>(expectedParams)) {
          reply.status.error = BusError::kBadReply;
          reply.status.message = servoName(res.packet.id) + " answered with " +
                                 std::to_string(res.packet.params.size()) + " bytes, expected " +
                                 std::to_string(expectedParams);
        } else {
          if (hasHardwareAlert(res.packet.error)) {
            reply.status.message =
                servoName(res.packet.id) + ": " + describeStatusError(res.packet.error);
          }
          reply.data = std::move(res.packet.params);
        }
      }
    }
    if (std::find(answered.begin(), answered.end(), false) == answered.end()) break;
    ++stats_.timeouts;
    if (parser_.midPacket()) sawPartial = true;
  }

  failure = {};
  const int attempts = options_.retries + 1;
  for (std::size_t i = 0; i < expectedIds.size(); ++i) {
    SyncReadReply& reply = replies[i];
    if (!answered[i]) {
      const std::string tail = " (" + std::to_string(attempts) + " attempts of " +
                               std::to_string(options_.timeout.count()) + " ms on " +
                               transport_->path() + ")";
      if (sawCorrupt) {
        reply.status = {BusError::kCorrupt, reply.id, 0,
                        servoName(reply.id) + " replied only with corrupted packets" + tail +
                            ": check the cable and connectors, or lower the baud rate"};
      } else {
        reply.status = {BusError::kTimeout, reply.id, 0,
                        "no " + std::string(sawPartial ? "complete " : "") + "reply from " +
                            servoName(reply.id) + tail +
                            ": check power, the bus cable, the servo ID and the baud rate "
                            "(factory default 57600)"};
      }
    }
    if (failure.ok() && !reply.status.ok()) failure = reply.status;
  }
  return replies;
}

BusResult<PingReply> BusClient::ping(std::uint8_t id) {
  BusResult<PingReply> result;
  if (!validUnicastId(id)) {
    result.status = invalid(id, "PING needs a servo id 0..252, got " + std::to_string(id));
    return result;
  }
  const std::array<std::uint8_t, 1> ids{id};
  auto replies = transact(pingPacket(id), ids, 3, result.status);
  if (result.ok()) {
    const Bytes& d = replies.front().data;
    result.value = {id, static_cast<std::uint16_t>(readLe(std::span(d).first(2))), d[2]};
    result.status = replies.front().status;
  }
  return result;
}

BusResult<Bytes> BusClient::read(std::uint8_t id, std::uint16_t address, std::uint16_t length) {
  BusResult<Bytes> result;
  if (!validUnicastId(id)) {
    result.status =
        invalid(id, "READ needs a servo id 0..252 (a broadcast READ gets no reply), got " +
                        std::to_string(id));
    return result;
  }
  if (length == 0) {
    result.status = invalid(id, "READ of 0 bytes");
    return result;
  }
  const std::array<std::uint8_t, 1> ids{id};
  auto replies = transact(readPacket(id, address, length), ids, length, result.status);
  if (result.ok()) {
    result.status = replies.front().status;
    result.value = std::move(replies.front().data);
  }
  return result;
}

BusResult<std::uint32_t> BusClient::read(std::uint8_t id, Register reg) {
  BusResult<std::uint32_t> result;
  BusResult<Bytes> raw = read(id, reg.address, reg.size);
  result.status = raw.status;
  if (raw.ok()) result.value = readLe(raw.value);
  return result;
}

BusStatus BusClient::write(std::uint8_t id, std::uint16_t address,
                           std::span<const std::uint8_t> data) {
  if (data.empty()) return invalid(id, "WRITE of 0 bytes");
  if (id == kBroadcastId) return sendOnly(writePacket(id, address, data), id);
  if (!validUnicastId(id)) {
    return invalid(id, "WRITE needs a servo id 0..252 or broadcast 254, got " + std::to_string(id));
  }
  const std::array<std::uint8_t, 1> ids{id};
  BusStatus status;
  auto replies = transact(writePacket(id, address, data), ids, 0, status);
  return status.ok() ? replies.front().status : status;
}

BusStatus BusClient::write(std::uint8_t id, Register reg, std::uint32_t value) {
  Bytes data;
  appendLe(data, value, reg.size);
  return write(id, reg.address, data);
}

BusResult<std::vector<SyncReadReply>> BusClient::syncRead(std::uint16_t address,
                                                          std::uint16_t length,
                                                          std::span<const std::uint8_t> ids) {
  BusResult<std::vector<SyncReadReply>> result;
  if (ids.empty() || length == 0) {
    result.status = invalid(kBroadcastId, "SYNC READ needs at least one id and one byte");
    return result;
  }
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (!validUnicastId(ids[i]) ||
        std::find(ids.begin(), ids.begin() + static_cast<std::ptrdiff_t>(i), ids[i]) !=
            ids.begin() + static_cast<std::ptrdiff_t>(i)) {
      result.status = invalid(ids[i], "SYNC READ ids must be distinct servo ids 0..252");
      return result;
    }
  }
  result.value = transact(syncReadPacket(address, length, ids), ids, length, result.status);
  return result;
}

BusStatus BusClient::syncWrite(std::uint16_t address, std::uint16_t length,
                               std::span<const SyncWriteEntry> entries) {
  if (entries.empty() || length == 0) {
    return invalid(kBroadcastId, "SYNC WRITE needs at least one entry and one byte");
  }
  for (const SyncWriteEntry& e : entries) {
    if (!validUnicastId(e.id)) return invalid(e.id, "SYNC WRITE ids must be servo ids 0..252");
    if (e.data.size() != length) {
      return invalid(e.id, "SYNC WRITE entry for " + servoName(e.id) + " has " +
                               std::to_string(e.data.size()) + " bytes, expected " +
                               std::to_string(length));
    }
  }
  return sendOnly(syncWritePacket(address, length, entries), kBroadcastId);
}

BusStatus BusClient::reboot(std::uint8_t id) {
  if (id == kBroadcastId) return sendOnly(rebootPacket(id), id);
  if (!validUnicastId(id)) {
    return invalid(id,
                   "REBOOT needs a servo id 0..252 or broadcast 254, got " + std::to_string(id));
  }
  const std::array<std::uint8_t, 1> ids{id};
  BusStatus status;
  auto replies = transact(rebootPacket(id), ids, 0, status);
  return status.ok() ? replies.front().status : status;
}

}  // namespace ballcloth::device::dxl
