// libFuzzer target for the Dynamixel Protocol 2.0 receiver (device/dynamixel/packet_parser.h).
// Byte 0 picks the direction (status / instruction) and seeds the chunk sizes; the rest is the
// stream. Besides memory errors it checks two properties and traps when one fails:
//   1. streaming: the stream fed in random chunks gives exactly the results of feeding it whole;
//   2. round trip: every packet accepted, rebuilt by the packet builder, parses back to itself.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "device/dynamixel/packet.h"
#include "device/dynamixel/packet_parser.h"

namespace {

using ballcloth::device::dxl::PacketParser;
using ballcloth::device::dxl::ParseResult;

bool same(const ParseResult& a, const ParseResult& b) {
  return a.error == b.error && a.packet.id == b.packet.id &&
         a.packet.instruction == b.packet.instruction && a.packet.error == b.packet.error &&
         a.packet.params == b.packet.params;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const auto direction =
      (data[0] & 1) ? PacketParser::Direction::kInstruction : PacketParser::Direction::kStatus;
  unsigned seed = data[0] | 1u;
  const std::span<const std::uint8_t> stream(data + 1, size - 1);

  PacketParser whole(direction);
  const std::vector<ParseResult> expected = whole.feed(stream);

  PacketParser chunked(direction);
  std::vector<ParseResult> got;
  for (std::size_t i = 0; i < stream.size();) {
    seed = seed * 1103515245u + 12345u;
    const std::size_t n = std::min<std::size_t>(1 + (seed >> 16) % 17, stream.size() - i);
    chunked.feed(stream.subspan(i, n), got);
    i += n;
  }
  if (got.size() != expected.size()) __builtin_trap();
  for (std::size_t i = 0; i < got.size(); ++i) {
    if (!same(got[i], expected[i])) __builtin_trap();
  }
  if (whole.buffered() != chunked.buffered()) __builtin_trap();

  for (const ParseResult& r : expected) {
    if (!r.ok()) continue;
    using namespace ballcloth::device::dxl;
    const Bytes rebuilt =
        direction == PacketParser::Direction::kStatus
            ? buildStatus(r.packet.id, r.packet.error, r.packet.params)
            : buildInstruction(r.packet.id, r.packet.instruction, r.packet.params);
    PacketParser again(direction);
    const std::vector<ParseResult> back = again.feed(rebuilt);
    if (back.size() != 1 || !same(back[0], r)) __builtin_trap();
  }
  return 0;
}
