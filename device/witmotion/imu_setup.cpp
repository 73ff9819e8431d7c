#include "device/witmotion/imu_setup.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <thread>

#include "device/witmotion/baud_detect.h"
#include "device/witmotion/commands.h"

namespace ballcloth::device::wit {
namespace {

// After a command, the sensor's reply to it (none) and the sets already on the way are not the
// new state: let them pass before listening.
constexpr double kSettleS = 0.2;

std::string sendAll(Transport& t, std::span<const std::uint8_t> bytes) {
  const IoResult w = t.write(bytes);
  if (!w.ok() || w.bytes != bytes.size()) {
    return "cannot write to the IMU on " + t.path() + " (" + toString(w.error) + ")";
  }
  return {};
}

int nearestSupportedRate(double hzMeasured) {
  int best = 0;
  for (OutputRate r :
       {OutputRate::k10Hz, OutputRate::k50Hz, OutputRate::k100Hz, OutputRate::k200Hz}) {
    if (best == 0 || std::abs(hz(r) - hzMeasured) < std::abs(best - hzMeasured)) best = hz(r);
  }
  return best;
}

void settle(Transport& t, const Clock& clock) {
  const double until = clock.nowS() + kSettleS;
  std::array<std::uint8_t, 256> buf{};
  while (clock.nowS() < until) {
    const IoResult r = t.read(buf, std::chrono::milliseconds(20));
    if (!r.ok()) return;
  }
}

std::string supportedBauds() {
  std::string s;
  for (int b : {4800, 9600, 19200, 38400, 57600, 115200, 230400}) {
    if (!s.empty()) s += ", ";
    s += std::to_string(b);
  }
  return s;
}

}  // namespace

ImuListen listenImu(Transport& transport, double seconds, const Clock& clock) {
  ImuListen out;
  transport.flushInput();
  FrameParser parser;
  std::array<std::uint8_t, 512> buf{};
  std::vector<Frame> frames;
  Eigen::Vector3d lastAcc{0, 0, 0};
  const double start = clock.nowS();
  const double end = start + seconds;
  double firstGyro = -1.0;
  double lastGyro = -1.0;
  std::uint64_t gyroFrames = 0;
  while (true) {
    const double now = clock.nowS();
    if (now >= end) break;
    const auto left = std::chrono::milliseconds(
        std::max<long>(1, static_cast<long>(std::ceil((end - now) * 1000.0))));
    const IoResult r = transport.read(buf, std::min(left, std::chrono::milliseconds(50)));
    if (!r.ok()) break;  // a link that fails reads as silence: the caller's checks say so
    const double t = clock.nowS();
    frames.clear();
    parser.feed(std::span<const std::uint8_t>(buf.data(), r.bytes), frames);
    for (const Frame& f : frames) {
      ++out.frames[f.type];
      if (f.type == frame_type::kAcceleration) lastAcc = f.vector();
      if (f.type != frame_type::kAngularVelocity) continue;
      if (firstGyro < 0.0) firstGyro = t;
      lastGyro = t;
      ++gyroFrames;
      out.readings.push_back(RestReading{t, f.vector(), lastAcc});
    }
  }
  out.seconds = clock.nowS() - start;
  out.parser = parser.stats();
  if (gyroFrames >= 2 && lastGyro > firstGyro) {
    out.rateHz = double(gyroFrames - 1) / (lastGyro - firstGyro);
    out.nearestRateHz = nearestSupportedRate(out.rateHz);
  }
  return out;
}

std::string openImu(Transport& transport, int baud, int* usedBaud, const Clock& clock) {
  const TransportStatus opened = transport.open(baud != 0 ? baud : commonBauds()[0]);
  if (!opened.ok()) return opened.message;
  if (baud == 0) {
    BaudDetectOptions detect;
    detect.clock = &clock;
    const BaudDetectResult detected = detectBaud(transport, {}, detect);
    if (!detected.ok()) return detected.error;
    baud = detected.baud;
  }
  *usedBaud = baud;
  return {};
}

ImuCommandResult setImuOutputRate(Transport& transport, int rateHz, const Clock& clock,
                                  double listenS) {
  ImuCommandResult result;
  result.baud = transport.baud();
  const std::optional<OutputRate> rate = outputRateForHz(rateHz);
  if (!rate) {
    result.error = "the IMU's output rate must be 10, 50, 100 or 200 Hz, got " +
                   std::to_string(rateHz);
    return result;
  }
  if (std::string e = sendAll(transport, persistentOutputRateSequence(*rate)); !e.empty()) {
    result.error = e;
    return result;
  }
  settle(transport, clock);
  result.listen = listenImu(transport, listenS, clock);
  if (result.listen.nearestRateHz != rateHz) {
    result.error = "the IMU did not take the rate: it sends at " +
                   std::to_string(static_cast<int>(std::lround(result.listen.rateHz))) +
                   " Hz after unlock, rate " + std::to_string(rateHz) +
                   " Hz and save (a write the sensor refused, or lost on the link); try again";
  }
  return result;
}

ImuCommandResult setImuBaud(Transport& transport, int baud, const Clock& clock, double listenS) {
  ImuCommandResult result;
  result.baud = transport.baud();
  const std::optional<Command> command = baudCommand(baud);
  if (!command) {
    result.error = "the IMU's baud rate must be one of " + supportedBauds() + ", got " +
                   std::to_string(baud);
    return result;
  }
  std::array<std::uint8_t, 15> bytes{};
  const Command parts[] = {unlockCommand(), *command, saveCommand()};
  auto it = bytes.begin();
  for (const Command& c : parts) it = std::copy(c.begin(), c.end(), it);
  if (std::string e = sendAll(transport, bytes); !e.empty()) {
    result.error = e;
    return result;
  }
  // The save reaches the sensor at the old rate; only then may the line change.
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::vector<int> rates{baud};
  for (int b : commonBauds()) {
    if (b != baud) rates.push_back(b);
  }
  BaudDetectOptions detect;
  detect.clock = &clock;
  const BaudDetectResult detected = detectBaud(transport, rates, detect);
  if (!detected.ok()) {
    result.error = "after unlock, baud " + std::to_string(baud) + " and save: " + detected.error;
    result.baud = 0;
    return result;
  }
  result.baud = detected.baud;
  if (detected.baud != baud) {
    result.error = "the IMU did not take the baud rate: it still answers at " +
                   std::to_string(detected.baud) + " baud after unlock, baud " +
                   std::to_string(baud) + " and save (a write the sensor refused, or lost on the "
                   "link); try again";
    return result;
  }
  result.listen = listenImu(transport, listenS, clock);
  return result;
}

RestResult measureRest(Transport& transport, double seconds, const Clock& clock,
                       const RestLimits& limits) {
  transport.flushInput();
  const double start = clock.nowS();
  ImuListen l = listenImu(transport, seconds, clock);
  // The window asked for, not the time listened: a link that failed early left a gap at the end.
  return analyseRest(l.readings, start, std::max(start + seconds, start + l.seconds), limits);
}

}  // namespace ballcloth::device::wit
