#include "device/emulators/bench_server.h"

#include <poll.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <ctime>
#include <exception>
#include <stdexcept>

#include "device/witmotion/frame.h"

namespace ballcloth::device {
namespace {

// A servo drops a packet whose bytes stop arriving for longer than this (the e-Manual's packet
// timeout is of the same order), so a torn packet cannot swallow the next request.
constexpr double kPacketTimeoutS = 0.1;
// Longest wait in one loop turn: how quickly stop and a returning client are noticed.
constexpr double kMaxWaitS = 0.01;
constexpr std::size_t kFrameSetBytes = 3 * wit::kFrameSize;
// Catching up frame by frame after a stall of this process: up to this long, in steps no shorter
// than this (a frame already due goes out at once).
constexpr double kMaxCatchUpS = 1.0;
constexpr double kMinCatchUpStepS = 1e-9;

double monotonicS() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

}  // namespace

std::unique_ptr<BenchServer> BenchServer::create(const BenchOptions& options, std::string* error) {
  std::string ignored;
  if (error == nullptr) error = &ignored;
  if (options.servoLink == options.imuLink) {
    *error = "the servo and IMU links must be different paths";
    return nullptr;
  }
  std::optional<WitmotionImuSim> imuSim;
  try {
    if (auto problem = validate(options.bench)) throw std::invalid_argument(*problem);
    imuSim.emplace(benchParams(options.params, options.bench), options.imu, options.imuRateHz,
                   options.calibration, options.bench);
    imuSim->setBaud(options.imuBaud);
    imuSim->setMountingTiltDeg(options.imuMountingTiltDeg.x(), options.imuMountingTiltDeg.y());
  } catch (const std::exception& e) {
    *error = e.what();
    return nullptr;
  }
  auto servoPty = PseudoTerminal::create(options.servoLink, error);
  if (!servoPty) return nullptr;
  auto imuPty = PseudoTerminal::create(options.imuLink, error);
  if (!imuPty) return nullptr;
  if (options.servoIds.empty()) {
    *error = "--servo-ids: at least one servo ID is needed";
    return nullptr;
  }
  for (std::uint8_t id : options.servoIds) {
    if (id > dxl::kMaxId) {
      *error = "--servo-ids: " + std::to_string(id) + " is not a servo ID (0..252)";
      return nullptr;
    }
  }
  if (dxl::codeFromBaud(options.servoBaud) < 0) {
    *error = "--servo-baud: " + std::to_string(options.servoBaud) +
             " is not a Dynamixel X-series baud (9600, 57600, 115200, 1000000, 2000000, 3000000, "
             "4000000, 4500000)";
    return nullptr;
  }
  DynamixelBusSim bus(options.servoIds, 2048, options.servoBaud);
  // The fingers' drives: the bench model's lag and backlash, in ticks of each finger's calibration.
  for (std::size_t i = 0; i < 2 && i < options.servoIds.size(); ++i) {
    if (DynamixelServoSim* s = bus.servo(options.servoIds[i])) {
      s->setDrive(ServoDrive{options.bench.servoLagS,
                             options.bench.backlashMm / options.calibration.fingers[i].mmPerTick});
    }
  }
  auto server = std::unique_ptr<BenchServer>(
      new BenchServer(std::move(servoPty), std::move(imuPty), std::move(bus), std::move(*imuSim)));
  // The first two IDs given are the fingers; with one servo the second finger stays level.
  server->fingerIds_ = {options.servoIds[0],
                        options.servoIds.size() > 1 ? options.servoIds[1] : dxl::kBroadcastId};
  return server;
}

BenchServer::BenchServer(std::unique_ptr<PseudoTerminal> servo, std::unique_ptr<PseudoTerminal> imu,
                         DynamixelBusSim bus, WitmotionImuSim imuSim)
    : servoPty_(std::move(servo)),
      imuPty_(std::move(imu)),
      bus_(std::move(bus)),
      imuSim_(std::move(imuSim)) {}

std::array<std::int32_t, 2> BenchServer::fingertipTicks() const {
  std::array<std::int32_t, 2> ticks{};
  for (std::size_t i = 0; i < 2; ++i) {
    const DynamixelServoSim* s = bus_.servo(fingerIds_[i]);
    // A servo whose ID a client changed is no longer a finger of this bench: hold its height.
    ticks[i] = s != nullptr ? static_cast<std::int32_t>(std::lround(s->fingertipTicks())) : 2048;
  }
  return ticks;
}

bool BenchServer::imuBaudMatches() const {
  const int host = imuPty_->lineBaud();
  return host == 0 || host == imuSim_.baud();
}

void BenchServer::advanceTo(double nowS) {
  double dt = nowS - clockS_;
  clockS_ = nowS;
  if (dt <= 0.0) return;
  frames_.clear();
  // When this process was not scheduled for a while, the servos and the ball catch up one IMU
  // period at a time: the ball sees the fingertips where the servos were at each frame, as on a
  // bench, whose physics does not wait for a process. Advanced in one step, the servos' whole
  // motion would reach the ball at the first frame and the frames after it would report a ball at
  // rest. (A stall past a second is skipped by the IMU anyway: witmotion_imu_sim.h.)
  if (dt <= kMaxCatchUpS) {
    for (double toFrame = imuSim_.timeToNextFrameS(); toFrame < dt;
         toFrame = imuSim_.timeToNextFrameS()) {
      const double step = std::max(toFrame, kMinCatchUpStepS);
      bus_.advance(step);
      imuSim_.advance(step, fingertipTicks(), frames_);
      dt -= step;
    }
  }
  bus_.advance(dt);
  imuSim_.advance(dt, fingertipTicks(), frames_);
  if (!imuBaudMatches()) {
    for (auto& b : frames_) b = static_cast<std::uint8_t>(noise_());
  }
  if (!frames_.empty() && !imuPty_->write(frames_)) {
    droppedImuFrameSets_ += frames_.size() / kFrameSetBytes;
  }
}

void BenchServer::serveServoInput() {
  std::array<std::uint8_t, 1024> buf{};
  const std::size_t n = servoPty_->read(buf, 0);
  if (n == 0) return;
  if (clockS_ - lastServoByteS_ > kPacketTimeoutS) bus_.resetReceiver();
  lastServoByteS_ = clockS_;
  bus_.setHostBaud(servoPty_->clientBaud());
  const double nowS = clockS_;
  for (BusReply& r : bus_.feedTimed(std::span<const std::uint8_t>(buf.data(), n))) {
    replies_.push_back({nowS + r.delayS, std::move(r.bytes)});
  }
  sendDueReplies();
}

void BenchServer::sendDueReplies() {
  std::size_t sent = 0;
  while (sent < replies_.size() && replies_[sent].dueS <= clockS_) {
    servoPty_->write(replies_[sent].bytes);
    ++sent;
  }
  replies_.erase(replies_.begin(), replies_.begin() + static_cast<std::ptrdiff_t>(sent));
}

double BenchServer::timeToNextReplyS() const {
  return replies_.empty() ? kMaxWaitS : replies_.front().dueS - clockS_;
}

void BenchServer::serveImuInput() {
  std::array<std::uint8_t, 256> buf{};
  const std::size_t n = imuPty_->read(buf, 0);
  if (n > 0 && imuBaudMatches()) imuSim_.feed(std::span<const std::uint8_t>(buf.data(), n));
}

void BenchServer::run(const std::atomic<bool>& stop) {
  const double startS = monotonicS();
  clockS_ = 0.0;
  // A plant that cannot go on (a physics step blew up) ends the bench: plantFailure() says why.
  while (!stop.load() && !imuSim_.ball().broken()) {
    // Only ports with a client are polled: a master without one reports POLLHUP at once.
    std::array<pollfd, 2> fds{};
    nfds_t count = 0;
    int servoIndex = -1;
    int imuIndex = -1;
    if (servoPty_->clientConnected()) {
      servoIndex = static_cast<int>(count);
      fds[count++] = pollfd{servoPty_->masterFd(), POLLIN, 0};
    }
    if (imuPty_->clientConnected()) {
      imuIndex = static_cast<int>(count);
      fds[count++] = pollfd{imuPty_->masterFd(), POLLIN, 0};
    }
    const double waitS =
        std::clamp(std::min(imuSim_.timeToNextFrameS(), timeToNextReplyS()), 0.0, kMaxWaitS);
    timespec ts{0, static_cast<long>(waitS * 1e9)};
    const int ready = ppoll(fds.data(), count, &ts, nullptr);
    const bool servoInput = ready > 0 && servoIndex >= 0 && (fds[servoIndex].revents & POLLIN) != 0;
    // Host bytes that waited while this process was not scheduled reached a real servo on time:
    // they count for its bus watchdog before the clock moves over the emulator's own stall.
    if (servoInput) bus_.noteTraffic();
    advanceTo(monotonicS() - startS);
    sendDueReplies();
    if (ready <= 0) continue;
    if (servoInput) serveServoInput();
    if (imuIndex >= 0 && (fds[imuIndex].revents & POLLIN) != 0) serveImuInput();
  }
}

std::string BenchServer::plantFailure() const {
  return imuSim_.ball().broken() ? imuSim_.ball().lastError() : std::string();
}

BenchCounters BenchServer::counters() const {
  return BenchCounters{bus_.stats(), bus_.parserStats(), imuSim_.stats(),
                       droppedImuFrameSets_.load()};
}

}  // namespace ballcloth::device
