// Throughput of the wire parsers (device/dynamixel/packet_parser.h,
// device/witmotion/frame_parser.h) in MB/s (bytes_per_second) and frames/s (items_per_second), fed
// in chunks of the given size: 1 byte (worst case, a byte-wise reader), 64 bytes (a typical
// USB-serial read), 4096 bytes.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "device/dynamixel/crc.h"
#include "device/dynamixel/packet.h"
#include "device/dynamixel/packet_parser.h"
#include "device/witmotion/frame_encoder.h"
#include "device/witmotion/frame_parser.h"

namespace {

using ballcloth::device::dxl::Bytes;
namespace dxl = ballcloth::device::dxl;
namespace wit = ballcloth::device::wit;

constexpr int kPackets = 4096;

// Replies to READ Present Position (15 bytes each), optionally with noise between them.
Bytes dxlStream(bool noisy, int& packets) {
  std::mt19937 rng(1);
  Bytes stream;
  packets = 0;
  for (int i = 0; i < kPackets; ++i) {
    Bytes value;
    dxl::appendLe(value, rng() % 4096, 4);
    const Bytes p = dxl::buildStatus(static_cast<std::uint8_t>(1 + i % 2), 0, value);
    stream.insert(stream.end(), p.begin(), p.end());
    ++packets;
    if (noisy) {
      for (int n = static_cast<int>(rng() % 6); n > 0; --n)
        stream.push_back(rng() % 2 ? 0xFF : 0x13);
    }
  }
  return stream;
}

Bytes witStream(int& frames) {
  Bytes stream;
  frames = 0;
  for (int i = 0; i < kPackets; ++i) {
    const wit::FrameBytes f = wit::encodeAngularVelocity(Eigen::Vector3d(i * 0.1, -i * 0.2, 3.0));
    stream.insert(stream.end(), f.begin(), f.end());
    ++frames;
  }
  return stream;
}

template <typename Parser, typename Out>
void feedInChunks(Parser& parser, const Bytes& stream, std::size_t chunk, Out& out) {
  for (std::size_t i = 0; i < stream.size(); i += chunk) {
    parser.feed(std::span(stream).subspan(i, std::min(chunk, stream.size() - i)), out);
  }
}

void report(benchmark::State& state, std::size_t bytes, int frames) {
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(bytes));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * frames);
}

void BM_DynamixelStatusParser(benchmark::State& state, bool noisy) {
  int packets = 0;
  const Bytes stream = dxlStream(noisy, packets);
  const auto chunk = static_cast<std::size_t>(state.range(0));
  std::vector<dxl::ParseResult> out;
  out.reserve(kPackets);
  dxl::PacketParser parser;
  for (auto _ : state) {
    out.clear();
    feedInChunks(parser, stream, chunk, out);
    if (out.size() != static_cast<std::size_t>(packets)) state.SkipWithError("lost packets");
    benchmark::DoNotOptimize(out.data());
  }
  report(state, stream.size(), packets);
}
BENCHMARK_CAPTURE(BM_DynamixelStatusParser, clean, false)->Arg(1)->Arg(64)->Arg(4096);
BENCHMARK_CAPTURE(BM_DynamixelStatusParser, noisy, true)->Arg(1)->Arg(64)->Arg(4096);

void BM_WitMotionFrameParser(benchmark::State& state) {
  int frames = 0;
  const Bytes stream = witStream(frames);
  const auto chunk = static_cast<std::size_t>(state.range(0));
  std::vector<wit::Frame> out;
  out.reserve(kPackets);
  wit::FrameParser parser;
  for (auto _ : state) {
    out.clear();
    feedInChunks(parser, stream, chunk, out);
    if (out.size() != static_cast<std::size_t>(frames)) state.SkipWithError("lost frames");
    benchmark::DoNotOptimize(out.data());
  }
  report(state, stream.size(), frames);
}
BENCHMARK(BM_WitMotionFrameParser)->Arg(1)->Arg(64)->Arg(4096);

void BM_DynamixelCrc16(benchmark::State& state) {
  Bytes data(static_cast<std::size_t>(state.range(0)));
  std::mt19937 rng(2);
  for (auto& b : data) b = static_cast<std::uint8_t>(rng());
  for (auto _ : state) benchmark::DoNotOptimize(dxl::crc16(data));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}
BENCHMARK(BM_DynamixelCrc16)->Arg(16)->Arg(1024);

}  // namespace
