#include "device/witmotion/baud_detect.h"

#include <array>
#include <cmath>
#include <vector>

#include "device/witmotion/commands.h"
#include "device/witmotion/frame_parser.h"

namespace ballcloth::device::wit {

BaudDetectResult detectBaud(Transport& transport, std::span<const int> rates,
                            const BaudDetectOptions& options) {
  const Clock& clock = options.clock ? *options.clock : *steadyClock();
  if (rates.empty()) rates = commonBauds();
  BaudDetectResult result;
  if (!transport.isOpen()) {
    result.error = "cannot detect the IMU baud rate: " + transport.path() + " is not open";
    return result;
  }
  std::string tried;
  std::array<std::uint8_t, 256> buffer{};
  std::vector<Frame> frames;
  for (int baud : rates) {
    if (!tried.empty()) tried += ", ";
    tried += std::to_string(baud);
    const TransportStatus set = transport.setBaud(baud);
    if (!set.ok()) {
      if (set.error == TransportError::kBadSettings) continue;  // this port cannot do the rate
      result.error = "cannot detect the IMU baud rate: " + set.message;
      return result;
    }
    transport.flushInput();
    FrameParser parser;
    const double deadline =
        clock.nowS() + std::chrono::duration<double>(options.listenPerRate).count();
    int seen = 0;
    while (seen < options.framesNeeded) {
      const auto left = std::chrono::milliseconds(std::lround((deadline - clock.nowS()) * 1000.0));
      if (left.count() <= 0) break;
      const IoResult r = transport.read(buffer, left);
      if (!r.ok()) {
        result.error = "cannot detect the IMU baud rate: reading " + transport.path() +
                       " failed (" + toString(r.error) + ")";
        return result;
      }
      frames.clear();
      parser.feed(std::span<const std::uint8_t>(buffer.data(), r.bytes), frames);
      seen += static_cast<int>(frames.size());
    }
    if (seen >= options.framesNeeded) {
      result.baud = baud;
      result.framesSeen = seen;
      return result;
    }
  }
  if (!rates.empty()) transport.setBaud(rates.front());
  result.error = "no WitMotion frames on " + transport.path() + " at " + tried +
                 " baud: check that the IMU is powered and paired, and that this is its port";
  return result;
}

}  // namespace ballcloth::device::wit
