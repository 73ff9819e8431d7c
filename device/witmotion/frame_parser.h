// FrameParser: a pure streaming parser for WitMotion frames (frame.h), fed byte chunks of any size.
// The robust rule of docs/hardware.md 6: whenever byte 0 of the candidate frame is not 0x55 or the
// sum fails, drop one byte and slide. No I/O, no time.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "device/witmotion/frame.h"

namespace ballcloth::device::wit {

struct FrameParserStats {
  std::uint64_t frames = 0;          // checksum-valid frames delivered
  std::uint64_t checksumErrors = 0;  // candidates starting with 0x55 whose sum failed
  std::uint64_t discardedBytes = 0;  // bytes dropped while sliding
  std::uint64_t resyncs = 0;         // runs of discarded bytes (each is at least one lost frame
                                     // on a clean link)
};

class FrameParser {
 public:
  // Consumes bytes and appends every valid frame to out, in stream order.
  void feed(std::span<const std::uint8_t> bytes, std::vector<Frame>& out);
  std::vector<Frame> feed(std::span<const std::uint8_t> bytes);

  void reset();
  std::size_t buffered() const { return size_; }
  const FrameParserStats& stats() const { return stats_; }

 private:
  void discardOne();

  std::array<std::uint8_t, kFrameSize> window_{};
  std::size_t size_ = 0;
  bool discarding_ = false;
  FrameParserStats stats_;
};

}  // namespace ballcloth::device::wit
