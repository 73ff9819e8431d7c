// FakeServoBus: X-series servos played on a FakeTransport for the bus client and driver tests. It
// answers PING, READ, WRITE, SYNC READ, SYNC WRITE and REBOOT from a byte control table per servo,
// refuses EEPROM writes with torque on (access error), and misbehaves on request: silence,
// corrupted CRCs, truncated replies, garbage, byte-at-a-time delivery, a sticky ERR byte.
#pragma once

#include <array>
#include <map>

#include "device/dynamixel/packet_parser.h"
#include "tests/support/fake_transport.h"

namespace ballcloth::device::test {

using dxl::Bytes;

class FakeServoBus {
 public:
  // Installs itself as transport's responder; transport must outlive it.
  explicit FakeServoBus(FakeTransport& transport);

  void addServo(std::uint8_t id, std::uint16_t modelNumber = 1030, std::uint8_t firmware = 38);
  std::uint32_t value(std::uint8_t id, std::uint16_t address, std::size_t size) const;
  void setValue(std::uint8_t id, std::uint16_t address, std::size_t size, std::uint32_t v);

  void silence(int requests) { silentRequests_ = requests; }
  void silenceServo(std::uint8_t id, int requests) { silentServo_[id] = requests; }
  void corrupt(int replies) { corruptReplies_ = replies; }
  void truncate(int replies) { truncatedReplies_ = replies; }
  void setGarbage(Bytes garbage) { garbage_ = std::move(garbage); }
  void setBytewise(bool on) { bytewise_ = on; }
  void setErrorByte(std::uint8_t id, std::uint8_t err) { errorByte_[id] = err; }
  // A status from this id is sent before each real reply (another device on the bus).
  void setStrayId(int id) { strayId_ = id; }

  int instructionsSeen() const { return instructions_; }

 private:
  void onWrite(FakeTransport& t, std::span<const std::uint8_t> bytes);
  void handle(FakeTransport& t, const dxl::Packet& p);
  void reply(FakeTransport& t, std::uint8_t id, const Bytes& params, std::uint8_t err = 0);

  dxl::PacketParser parser_{dxl::PacketParser::Direction::kInstruction};
  std::map<std::uint8_t, std::array<std::uint8_t, 256>> tables_;
  std::map<std::uint8_t, std::uint8_t> errorByte_;
  std::map<std::uint8_t, int> silentServo_;
  int silentRequests_ = 0;
  int corruptReplies_ = 0;
  int truncatedReplies_ = 0;
  Bytes garbage_;
  bool bytewise_ = false;
  int strayId_ = -1;
  int instructions_ = 0;
};

}  // namespace ballcloth::device::test
