// libFuzzer target for the WitMotion frame parser (device/witmotion/frame_parser.h). Byte 0 seeds
// the chunk sizes. Checks, trapping on failure: the chunked stream gives the same frames and stats
// as the whole stream; every frame re-encodes to bytes that parse back to it; no frame is invented
// (frames * 11 + discarded bytes + buffered bytes == stream length).
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "device/witmotion/frame_encoder.h"
#include "device/witmotion/frame_parser.h"

using namespace ballcloth::device::wit;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  unsigned seed = data[0] | 1u;
  const std::span<const std::uint8_t> stream(data + 1, size - 1);

  FrameParser whole;
  const std::vector<Frame> expected = whole.feed(stream);
  FrameParser chunked;
  std::vector<Frame> got;
  for (std::size_t i = 0; i < stream.size();) {
    seed = seed * 1103515245u + 12345u;
    const std::size_t n = std::min<std::size_t>(1 + (seed >> 16) % 23, stream.size() - i);
    chunked.feed(stream.subspan(i, n), got);
    i += n;
  }
  if (got.size() != expected.size()) __builtin_trap();
  for (std::size_t i = 0; i < got.size(); ++i) {
    if (got[i].type != expected[i].type || got[i].raw != expected[i].raw) __builtin_trap();
  }
  const FrameParserStats& s = whole.stats();
  if (s.frames != chunked.stats().frames || s.discardedBytes != chunked.stats().discardedBytes) {
    __builtin_trap();
  }
  if (s.frames * kFrameSize + s.discardedBytes + whole.buffered() != stream.size())
    __builtin_trap();
  for (const Frame& f : expected) {
    FrameParser again;
    const std::vector<Frame> back = again.feed(encodeFrame(f.type, f.raw));
    if (back.size() != 1 || back[0].raw != f.raw || back[0].type != f.type) __builtin_trap();
  }
  return 0;
}
