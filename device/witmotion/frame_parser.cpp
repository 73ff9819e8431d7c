#include "device/witmotion/frame_parser.h"

#include <algorithm>
#include <cstring>

namespace ballcloth::device::wit {
namespace {

bool valid(const std::uint8_t* f) {
  return f[0] == kFrameStart && checksum(f, kFrameSize - 1) == f[kFrameSize - 1];
}

Frame decode(const std::uint8_t* f) {
  Frame frame;
  frame.type = f[1];
  for (std::size_t i = 0; i < 4; ++i) {
    frame.raw[i] = static_cast<std::int16_t>(static_cast<std::uint16_t>(f[2 + 2 * i]) |
                                             static_cast<std::uint16_t>(f[3 + 2 * i] << 8));
  }
  return frame;
}

}  // namespace

std::vector<Frame> FrameParser::feed(std::span<const std::uint8_t> bytes) {
  std::vector<Frame> out;
  feed(bytes, out);
  return out;
}

void FrameParser::reset() {
  size_ = 0;
  discarding_ = false;
}

void FrameParser::discardOne() {
  ++stats_.discardedBytes;
  if (!discarding_) {
    ++stats_.resyncs;
    discarding_ = true;
  }
}

void FrameParser::feed(std::span<const std::uint8_t> bytes, std::vector<Frame>& out) {
  std::size_t i = 0;
  const std::size_t n = bytes.size();
  while (i < n) {
    if (size_ == 0) {
      // Fast path: whole frames straight from the input.
      if (n - i >= kFrameSize && valid(bytes.data() + i)) {
        out.push_back(decode(bytes.data() + i));
        ++stats_.frames;
        discarding_ = false;
        i += kFrameSize;
        continue;
      }
      if (bytes[i] != kFrameStart) {
        discardOne();
        ++i;
        continue;
      }
      if (n - i >= kFrameSize) {  // starts with 0x55 but the sum fails
        ++stats_.checksumErrors;
        discardOne();
        ++i;
        continue;
      }
    }
    // Slow path: a frame split across chunks.
    const std::size_t take = std::min(kFrameSize - size_, n - i);
    std::memcpy(window_.data() + size_, bytes.data() + i, take);
    size_ += take;
    i += take;
    while (size_ == kFrameSize) {
      if (valid(window_.data())) {
        out.push_back(decode(window_.data()));
        ++stats_.frames;
        discarding_ = false;
        size_ = 0;
        break;
      }
      ++stats_.checksumErrors;
      // Drop byte 0, then slide to the next 0x55 among the bytes already held.
      std::size_t next = 1;
      discardOne();
      while (next < size_ && window_[next] != kFrameStart) {
        discardOne();
        ++next;
      }
      std::memmove(window_.data(), window_.data() + next, size_ - next);
      size_ -= next;
      if (size_ > 0) {
        const std::size_t more = std::min(kFrameSize - size_, n - i);
        std::memcpy(window_.data() + size_, bytes.data() + i, more);
        size_ += more;
        i += more;
      }
    }
  }
}

}  // namespace ballcloth::device::wit
