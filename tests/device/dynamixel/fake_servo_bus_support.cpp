#include "tests/device/dynamixel/fake_servo_bus_support.h"

#include "device/dynamixel/control_table.h"
#include "device/dynamixel/packet.h"

namespace ballcloth::device::test {

using namespace dxl;

FakeServoBus::FakeServoBus(FakeTransport& transport) {
  transport.setResponder(
      [this](FakeTransport& t, std::span<const std::uint8_t> b) { onWrite(t, b); });
}

void FakeServoBus::addServo(std::uint8_t id, std::uint16_t modelNumber, std::uint8_t firmware) {
  auto& t = tables_[id];
  t.fill(0);
  t[reg::kModelNumber.address] = static_cast<std::uint8_t>(modelNumber & 0xFF);
  t[reg::kModelNumber.address + 1] = static_cast<std::uint8_t>(modelNumber >> 8);
  t[reg::kFirmwareVersion.address] = firmware;
  t[reg::kId.address] = id;
  t[reg::kBaudRate.address] = baud_code::k57600;
  t[reg::kOperatingMode.address] = kOperatingModePosition;
  setValue(id, reg::kMaxPositionLimit.address, 4, 4095);
  setValue(id, reg::kPresentPosition.address, 4, 2048);
}

std::uint32_t FakeServoBus::value(std::uint8_t id, std::uint16_t address, std::size_t size) const {
  const auto& t = tables_.at(id);
  return readLe(std::span(t).subspan(address, size));
}

void FakeServoBus::setValue(std::uint8_t id, std::uint16_t address, std::size_t size,
                            std::uint32_t v) {
  auto& t = tables_.at(id);
  for (std::size_t i = 0; i < size; ++i) t[address + i] = static_cast<std::uint8_t>(v >> (8 * i));
}

void FakeServoBus::onWrite(FakeTransport& t, std::span<const std::uint8_t> bytes) {
  for (const ParseResult& r : parser_.feed(bytes)) {
    if (!r.ok()) continue;  // a real servo ignores a corrupted instruction
    ++instructions_;
    if (silentRequests_ > 0) {
      --silentRequests_;
      continue;
    }
    handle(t, r.packet);
  }
}

void FakeServoBus::reply(FakeTransport& t, std::uint8_t id, const Bytes& params, std::uint8_t err) {
  if (auto s = silentServo_.find(id); s != silentServo_.end() && s->second > 0) {
    --s->second;
    return;
  }
  if (auto e = errorByte_.find(id); e != errorByte_.end()) err = e->second;
  Bytes out = garbage_;
  if (strayId_ >= 0) {
    const Bytes stray = buildStatus(static_cast<std::uint8_t>(strayId_), 0, params);
    out.insert(out.end(), stray.begin(), stray.end());
  }
  Bytes packet = buildStatus(id, err, params);
  if (corruptReplies_ > 0) {
    --corruptReplies_;
    packet.back() ^= 0x5A;
  } else if (truncatedReplies_ > 0) {
    --truncatedReplies_;
    packet.resize(packet.size() - 3);
  }
  out.insert(out.end(), packet.begin(), packet.end());
  if (bytewise_) {
    t.pushInputBytewise(out);
  } else {
    t.pushInput(out);
  }
}

void FakeServoBus::handle(FakeTransport& t, const Packet& p) {
  const auto& prm = p.params;
  auto readAt = [&](std::uint8_t id, std::uint16_t address, std::uint16_t length) {
    const auto& table = tables_.at(id);
    if (address + length > table.size()) return reply(t, id, {}, 0x04);
    reply(t, id, Bytes(table.begin() + address, table.begin() + address + length));
  };
  auto writeAt = [&](std::uint8_t id, std::uint16_t address, std::span<const std::uint8_t> data) {
    auto& table = tables_.at(id);
    if (address + data.size() > table.size()) return std::uint8_t{0x04};
    if (address < kEepromEnd && table[reg::kTorqueEnable.address] != 0) return std::uint8_t{0x07};
    for (std::size_t i = 0; i < data.size(); ++i) table[address + i] = data[i];
    return std::uint8_t{0};
  };
  const bool known = tables_.count(p.id) > 0;
  switch (p.instruction) {
    case instruction::kPing:
      if (known) {  // model number (address 0, 2 bytes) and firmware version (address 6)
        const auto& table = tables_.at(p.id);
        reply(t, p.id, {table[0], table[1], table[reg::kFirmwareVersion.address]});
      }
      break;
    case instruction::kRead:
      if (known && prm.size() == 4) {
        readAt(p.id, static_cast<std::uint16_t>(readLe(std::span(prm).first(2))),
               static_cast<std::uint16_t>(readLe(std::span(prm).subspan(2, 2))));
      }
      break;
    case instruction::kWrite:
      if ((known || p.id == kBroadcastId) && prm.size() > 2) {
        const auto address = static_cast<std::uint16_t>(readLe(std::span(prm).first(2)));
        if (p.id == kBroadcastId) {
          for (auto& [id, table] : tables_) writeAt(id, address, std::span(prm).subspan(2));
        } else {
          reply(t, p.id, {}, writeAt(p.id, address, std::span(prm).subspan(2)));
        }
      }
      break;
    case instruction::kSyncRead:
      if (prm.size() > 4) {
        const auto address = static_cast<std::uint16_t>(readLe(std::span(prm).first(2)));
        const auto length = static_cast<std::uint16_t>(readLe(std::span(prm).subspan(2, 2)));
        for (std::size_t i = 4; i < prm.size(); ++i) {
          if (tables_.count(prm[i])) readAt(prm[i], address, length);
        }
      }
      break;
    case instruction::kSyncWrite:
      if (prm.size() > 4) {
        const auto address = static_cast<std::uint16_t>(readLe(std::span(prm).first(2)));
        const auto length = static_cast<std::size_t>(readLe(std::span(prm).subspan(2, 2)));
        for (std::size_t i = 4; i + length < prm.size() + 1; i += length + 1) {
          if (tables_.count(prm[i]))
            writeAt(prm[i], address, std::span(prm).subspan(i + 1, length));
        }
      }
      break;
    case instruction::kReboot:
      if (known) {
        tables_.at(p.id)[reg::kTorqueEnable.address] = 0;
        tables_.at(p.id)[reg::kHardwareErrorStatus.address] = 0;
        reply(t, p.id, {});
      }
      break;
    default:
      if (known) reply(t, p.id, {}, 0x02);
      break;
  }
}

}  // namespace ballcloth::device::test
