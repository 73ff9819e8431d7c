// FaultInjectingTransport: a Transport for tests that stands between a driver and the device it
// talks to (usually an emulator behind a FakeTransport) and damages the traffic on request, so the
// driver's error handling is tested against the real protocol simulator rather than a second,
// hand-written one that misbehaves on cue.
//
// Faults on what the device sends are applied per packet, where a packet is one chunk as the inner
// transport delivers it in one read (EmulatedServoBus queues one status packet per chunk; the
// emulated IMU one frame set): drop, corrupt (the last byte is flipped, which breaks any checksum),
// truncate, delay; a schedule lets a test pass some packets and hit a later one. Byte faults drop
// the next N bytes wherever the packets fall; garbage (or a stray packet) can be slipped in before
// the next packet; delivery can be cut into pieces of a few bytes; the device can go silent. On
// what the driver sends, the next N writes can be dropped or corrupted. unplug() makes the link
// fail as a pulled USB adapter does, and open() fail until replug().
//
// A delayed packet is still "on the wire" until it is due: flushInput() does not discard it, so a
// late reply can meet the next request, as on a real bus. Thread-safe in the way Transport asks
// for (one reader, one writer), and the fault controls may be called from any thread. Delays and
// read timeouts run on the Clock given (the steady clock by default; the inner transport
// should share it).
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <vector>

#include "device/common/clock.h"
#include "device/transport/transport.h"

namespace ballcloth::device {

class FaultInjectingTransport final : public Transport {
 public:
  using Bytes = std::vector<std::uint8_t>;

  // What happens to one packet from the device.
  enum class PacketFault { kPass, kDrop, kCorrupt, kTruncate, kDelay };

  explicit FaultInjectingTransport(std::unique_ptr<Transport> inner,
                                   std::shared_ptr<Clock> clock = steadyClock());

  Transport& inner() { return *inner_; }

  std::string path() const override;
  TransportStatus open(int baud) override;
  TransportStatus setBaud(int baud) override;
  int baud() const override;
  void close() override;
  bool isOpen() const override;
  IoResult write(std::span<const std::uint8_t> bytes) override;
  IoResult read(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) override;
  void flushInput() override;
  TransportStatus lastError() const override;

  // --- From the device -------------------------------------------------------------------------
  // Appends to the schedule: the next packets get these faults, one each, in order; packets past
  // the end of the schedule pass.
  void scheduleReplies(const std::vector<PacketFault>& faults);
  void dropReplies(int count) { repeat(PacketFault::kDrop, count); }
  void corruptReplies(int count) { repeat(PacketFault::kCorrupt, count); }
  void truncateReplies(int count) { repeat(PacketFault::kTruncate, count); }
  void delayReplies(int count) { repeat(PacketFault::kDelay, count); }
  // How many bytes a truncated packet loses (3 by default) and how late a delayed one comes.
  void setTruncation(std::size_t bytes);
  void setDelay(std::chrono::milliseconds delay);
  // The next count bytes from the device are lost, across packets.
  void dropReplyBytes(std::size_t count);
  // bytes reach the driver just before the next packet (garbage, or another device's packet).
  void injectBeforeNextReply(Bytes bytes);
  // While silent every packet from the device is lost (the device hangs, the cable is cut).
  void setSilent(bool silent);
  // At most maxBytes per read (1: byte at a time, as a slow USB adapter can deliver); 0 = no limit.
  void setMaxBytesPerRead(std::size_t maxBytes);

  // --- From the driver -------------------------------------------------------------------------
  // The next count writes do not reach the device (they still report success, as a UART does).
  void dropWrites(int count);
  // The next count writes reach the device with their last byte flipped.
  void corruptWrites(int count);

  // --- The link --------------------------------------------------------------------------------
  // Reads and writes fail with kDisconnected, and open() with kNotFound, until replug().
  void unplug();
  void replug();

  // Packets from the device that a fault dropped (silence included), for assertions.
  int droppedReplies() const;

 private:
  struct Staged {
    Bytes bytes;
    std::size_t offset = 0;
    double dueAtS = 0.0;
  };

  void repeat(PacketFault fault, int count);
  // Applies the faults to one chunk from the device and stages what is left. mutex_ held.
  void stageLocked(Bytes chunk);
  IoResult failLocked(TransportError error, const char* what);

  std::unique_ptr<Transport> inner_;
  const std::shared_ptr<Clock> clock_;
  mutable std::mutex mutex_;
  std::deque<Staged> staged_;
  std::deque<PacketFault> schedule_;
  std::size_t truncation_ = 3;
  std::chrono::milliseconds delay_{50};
  std::size_t droppedBytesLeft_ = 0;
  Bytes injectBefore_;
  bool silent_ = false;
  std::size_t maxBytesPerRead_ = 0;
  int dropWrites_ = 0;
  int corruptWrites_ = 0;
  bool unplugged_ = false;
  int droppedReplies_ = 0;
  TransportStatus lastError_;
};

}  // namespace ballcloth::device
