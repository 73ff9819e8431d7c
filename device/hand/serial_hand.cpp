#include "device/hand/serial_hand.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "device/hand/serial_imu_link.h"
#include "device/hand/serial_servo_link.h"
#include "device/transport/open_transport.h"

namespace ballcloth::device {
namespace {

constexpr auto kTorqueConfirmTimeout = std::chrono::milliseconds(200);
constexpr std::size_t kMaxQueuedSamples = 200000;  // about 15 min at 200 Hz undrained

// This hand watches the IMU link itself (imuTimeoutS, serial_hand.h), so its safety layer does not.
SafetyConfig withoutImuWatchdog(SafetyConfig c) {
  c.requireImu = false;
  return c;
}

SerialHandOptions checked(SerialHandOptions o) {
  if (!o.transportFactory) o.transportFactory = makeTransport;
  if (!o.clock) o.clock = steadyClock();
  if (auto e = validate(o)) throw std::invalid_argument(*e);
  return o;
}

}  // namespace

std::optional<std::string> validate(const SerialHandOptions& o) {
  if (o.ports.servoPort.empty()) return "the serial hand needs a servo port";
  if (o.ports.imuPort.empty()) return "the serial hand needs an IMU port";
  if (o.ports.servoPort == o.ports.imuPort) {
    return "the servo and IMU ports are the same path (" + o.ports.servoPort + ")";
  }
  if (o.ports.servoBaud <= 0) return "servo baud must be positive";
  if (o.ports.imuBaud < 0) return "IMU baud must be positive, or 0 to auto-detect";
  if (auto e = validate(o.safety)) return e;
  if (auto e = dxl::validate(o.calibration)) return e;
  if (auto e = validate(o.imuCorrection)) return "IMU correction: " + *e;
  if (!(o.servoRateHz >= 1.0 && o.servoRateHz <= 1000.0)) return "servo rate must be 1..1000 Hz";
  if (!(o.imuTimeoutS > 0.0 && o.imuTimeoutS < 10.0)) return "IMU timeout must be in (0, 10) s";
  if (!(o.servoTimeoutS > 0.0 && o.servoTimeoutS < 10.0))
    return "servo timeout must be in (0, 10) s";
  if (!(o.busWatchdogS == 0.0 || (o.busWatchdogS >= 0.02 && o.busWatchdogS <= 2.54))) {
    return "the servos' bus watchdog must be 0 (off) or 0.02..2.54 s, got " +
           std::to_string(o.busWatchdogS) + " s";
  }
  if (o.busWatchdogS > 0.0 && o.servoTimeoutS <= o.busWatchdogS) {
    return "the servo timeout (" + std::to_string(o.servoTimeoutS) +
           " s) must be longer than the servos' bus watchdog (" + std::to_string(o.busWatchdogS) +
           " s), so that a link is called lost only once the servos have stopped by themselves";
  }
  if (o.realtimePriority < 0 || o.realtimePriority > 99) {
    return "real-time priority must be 0 (off) or 1..99, got " + std::to_string(o.realtimePriority);
  }
  if (!(o.reconnectIntervalS > 0.0 && o.reconnectIntervalS < 60.0)) {
    return "reconnect interval must be in (0, 60) s";
  }
  return std::nullopt;
}

SerialHand::SerialHand(SerialHandOptions options)
    : options_(checked(std::move(options))),
      servo_(std::make_unique<SerialServoLink>(options_)),
      imu_(std::make_unique<SerialImuLink>(options_)),
      safety_(withoutImuWatchdog(options_.safety)),
      queue_(kMaxQueuedSamples),
      roundTripsMs_(kRoundTripWindow, 0.0) {}

SerialHand::~SerialHand() { disconnect(); }

std::string SerialHand::describe() const {
  return "serial hand: servos on " + options_.ports.servoPort + ", IMU on " +
         options_.ports.imuPort;
}

double SerialHand::timeS() const { return options_.clock->nowS() - epochS_; }

ConnectFailure SerialHand::connect() {
  disconnect();
  epochS_ = options_.clock->nowS();
  if (ConnectFailure f = servo_->open(); !f.ok()) return f;
  int baud = 0;
  if (ConnectFailure f = imu_->open(options_.ports.imuBaud, &baud); !f.ok()) {
    servo_->close();
    return f;
  }
  imuBaud_ = baud;
  const auto present = servo_->servos().presentMm();
  if (!present.ok()) {
    servo_->close();
    imu_->close();
    const std::string& port = options_.ports.servoPort;
    return connectFailure(ConnectFailureCode::kServosSilent, port,
                          portMessage(HandLink::kServoBus, port, present.status.message));
  }
  {
    std::lock_guard lock(mutex_);
    const double now = timeS();
    safety_ = SafetyLimits(withoutImuWatchdog(options_.safety));
    safety_.reset(now, present.value);
    // Hold where the fingertips are until told otherwise, clamped into the travel.
    targets_.setFixed(
        present.value.cwiseMax(-options_.safety.travelMm).cwiseMin(options_.safety.travelMm));
    lastPresentMm_ = present.value;
    lastCmdMm_ = present.value;
    servoTorqueOn_ = false;
    if (options_.torqueOnConnect && safety_.setTorque(true, now)) {
      servoTorqueOn_ = servo_->servos().setTorque(true).ok();
    }
    status_ = HandStatus{};
    status_.servoLink = LinkState::kUp;
    status_.imuLink = LinkState::kConnecting;
    queue_.clear();
    sampleRate_.reset();
    sampleClock_.reset();
    roundTripNext_ = 0;
    roundTripCount_ = 0;
    connected_ = true;
  }
  stop_ = false;
  servoThread_ = std::thread([this] { servoLoop(); });
  imuThread_ = std::thread([this] { imuLoop(); });
  return {};
}

void SerialHand::disconnect() {
  {
    std::lock_guard lock(mutex_);
    if (!connected_) return;
    connected_ = false;
    stop_ = true;
  }
  wake_.notify_all();
  servoWake_.notify_all();
  imuWake_.notify_all();
  if (servoThread_.joinable()) servoThread_.join();
  if (imuThread_.joinable()) imuThread_.join();
  if (servo_->isOpen()) servo_->servos().setTorque(false);  // leave the bench limp
  servo_->close();
  imu_->close();
  std::lock_guard lock(mutex_);
  servoTorqueOn_ = false;
  status_.servoLink = LinkState::kDisconnected;
  status_.imuLink = LinkState::kDisconnected;
}

void SerialHand::setTargets(const Eigen::Vector2d& zMm) {
  std::lock_guard lock(mutex_);
  targets_.setFixed(zMm);
}

void SerialHand::setTargetFunction(TargetFunction f) {
  std::lock_guard lock(mutex_);
  targets_.setFunction(std::move(f));
}

// Torque requests wait (briefly) for the servos to confirm, so that status() right after them
// tells the truth and a caller never mistakes "requested" for "done".
void SerialHand::setTorque(bool on) {
  std::unique_lock lock(mutex_);
  if (!safety_.setTorque(on, timeS())) {
    // The safety layer's message says so (kTorqueRefusedMessage), as on every hand; an older link
    // message must not hide it.
    status_.message.clear();
    return;
  }
  torqueRequestPending_ = true;
  servoWake_.notify_all();
  if (!connected_) return;
  wake_.wait_for(lock, kTorqueConfirmTimeout, [&] {
    return servoTorqueOn_ == safety_.torqueOn() || status_.servoLink != LinkState::kUp;
  });
}

void SerialHand::emergencyStop() {
  std::unique_lock lock(mutex_);
  safety_.emergencyStop();
  torqueRequestPending_ = true;
  servoWake_.notify_all();
  if (!connected_) return;
  wake_.wait_for(lock, kTorqueConfirmTimeout,
                 [&] { return !servoTorqueOn_ || status_.servoLink != LinkState::kUp; });
}

void SerialHand::clearEmergencyStop() {
  std::lock_guard lock(mutex_);
  safety_.clearEmergencyStop();
}

HandStatus SerialHand::status() const {
  std::lock_guard lock(mutex_);
  HandStatus s = status_;
  const double now = timeS();
  // A link in doubt (kConnecting: a late or missing reply) still has the torque on: the servos hold
  // it until they are told otherwise or their own bus watchdog stops them.
  const bool linkAlive =
      status_.servoLink == LinkState::kUp || status_.servoLink == LinkState::kConnecting;
  s.torqueOn = servoTorqueOn_ && linkAlive;
  s.emergencyStopped = safety_.emergencyStopped();
  s.sampleRateHz = sampleRate_.rateHz(now);
  s.lastSampleAgeS = sampleRate_.ageS(now);
  s.droppedFrames += queue_.dropped();
  if (!s.torqueOn) {
    s.torqueOffCause = safety_.torqueOffCause();
    // The safety layer allows it, the servos have not confirmed it (yet).
    if (s.torqueOffCause.empty()) s.torqueOffCause = "waiting for the servos to confirm the torque";
  }
  if (s.message.empty()) s.message = safety_.message();
  return s;
}

std::size_t SerialHand::takeSamples(std::vector<Sample>& out) { return queue_.takeAll(out); }

SerialHand::RoundTrips SerialHand::servoRoundTrips() const {
  std::vector<double> ms;
  RoundTrips r;
  {
    std::lock_guard lock(mutex_);
    r.count = roundTripCount_;
    const auto n = static_cast<std::size_t>(std::min<long>(roundTripCount_, kRoundTripWindow));
    ms.assign(roundTripsMs_.begin(), roundTripsMs_.begin() + static_cast<std::ptrdiff_t>(n));
  }
  if (ms.empty()) return r;
  std::sort(ms.begin(), ms.end());
  const auto at = [&](double q) {
    return ms[static_cast<std::size_t>(std::lround(q * static_cast<double>(ms.size() - 1)))];
  };
  r.p50Ms = at(0.5);
  r.p99Ms = at(0.99);
  r.maxMs = ms.back();
  return r;
}

// mutex_ held. The ring was allocated at construction: the servo thread allocates nothing here.
void SerialHand::noteRoundTrip(double ms) {
  roundTripsMs_[roundTripNext_] = ms;
  roundTripNext_ = (roundTripNext_ + 1) % roundTripsMs_.size();
  ++roundTripCount_;
}

// mutex_ held. message names the link and the silence; it becomes the torque-off cause too. An IMU
// loss leaves the torque alone when the safety config does not require the IMU.
void SerialHand::noteLoss(LinkState& state, const std::string& message) {
  state = LinkState::kLost;
  status_.message = message;
  if (&state == &status_.servoLink || options_.safety.requireImu) safety_.fault(message);
  wake_.notify_all();  // a torque request waiting for the servos gives up
}

}  // namespace ballcloth::device
