#include "device/hand/serial_hand.h"

#include <algorithm>
#include <stdexcept>

#include "device/hand/serial_imu_link.h"
#include "device/hand/serial_servo_link.h"
#include "device/transport/open_transport.h"

namespace ballcloth::device {
namespace {

constexpr auto kTorqueConfirmTimeout = std::chrono::milliseconds(200);

SerialHandOptions checked(SerialHandOptions o) {
  if (!o.transportFactory) o.transportFactory = makeTransport;
  if (auto e = validate(o)) throw std::invalid_argument(*e);
  return o;
}

}  // namespace

std::string SerialHand::portMessage(const char* what, const std::string& path,
                                    const std::string& detail) {
  return std::string(what) + " on " + path + ": " + detail;
}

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
  if (!(o.servoRateHz >= 1.0 && o.servoRateHz <= 1000.0)) return "servo rate must be 1..1000 Hz";
  if (!(o.imuTimeoutS > 0.0 && o.imuTimeoutS < 10.0)) return "IMU timeout must be in (0, 10) s";
  if (!(o.servoTimeoutS > 0.0 && o.servoTimeoutS < 10.0))
    return "servo timeout must be in (0, 10) s";
  if (!(o.reconnectIntervalS > 0.0 && o.reconnectIntervalS < 60.0)) {
    return "reconnect interval must be in (0, 60) s";
  }
  return std::nullopt;
}

SerialHand::SerialHand(SerialHandOptions options)
    : options_(checked(std::move(options))),
      servo_(std::make_unique<SerialServoLink>(options_)),
      imu_(std::make_unique<SerialImuLink>(options_)),
      safety_(options_.safety) {}

SerialHand::~SerialHand() { disconnect(); }

std::string SerialHand::describe() const {
  return "serial hand: servos on " + options_.ports.servoPort + ", IMU on " +
         options_.ports.imuPort;
}

double SerialHand::timeS() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - epoch_).count();
}

std::string SerialHand::connect() {
  disconnect();
  epoch_ = std::chrono::steady_clock::now();
  if (std::string e = servo_->open(); !e.empty()) {
    return portMessage("servo bus", options_.ports.servoPort, e);
  }
  int baud = 0;
  if (std::string e = imu_->open(options_.ports.imuBaud, &baud); !e.empty()) {
    servo_->close();
    return portMessage("IMU", options_.ports.imuPort, e);
  }
  imuBaud_ = baud;
  const auto present = servo_->servos().presentMm();
  if (!present.ok()) {
    servo_->close();
    imu_->close();
    return portMessage("servo bus", options_.ports.servoPort, present.status.message);
  }
  {
    std::lock_guard lock(mutex_);
    const double now = timeS();
    safety_ = SafetyLimits(options_.safety);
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
    recentSampleS_.clear();
    lastSampleS_ = -1.0;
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
  wake_.notify_all();
  if (!connected_) return;
  wake_.wait_for(lock, kTorqueConfirmTimeout, [&] {
    return servoTorqueOn_ == safety_.torqueOn() || status_.servoLink != LinkState::kUp;
  });
}

void SerialHand::emergencyStop() {
  std::unique_lock lock(mutex_);
  safety_.emergencyStop();
  torqueRequestPending_ = true;
  wake_.notify_all();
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
  s.torqueOn = servoTorqueOn_ && status_.servoLink == LinkState::kUp;
  s.emergencyStopped = safety_.emergencyStopped();
  s.sampleRateHz = 0.0;
  for (double t : recentSampleS_) {
    if (t > now - 1.0) s.sampleRateHz += 1.0;
  }
  s.lastSampleAgeS = lastSampleS_ < 0 ? now : now - lastSampleS_;
  if (s.message.empty()) s.message = safety_.message();
  return s;
}

std::size_t SerialHand::takeSamples(std::vector<Sample>& out) {
  std::lock_guard lock(mutex_);
  const std::size_t n = queue_.size();
  out.insert(out.end(), std::make_move_iterator(queue_.begin()),
             std::make_move_iterator(queue_.end()));
  queue_.clear();
  return n;
}

// mutex_ held.
void SerialHand::noteLoss(LinkState& state, const std::string& message, double nowS) {
  state = LinkState::kLost;
  status_.message = message;
  safety_.setTorque(false, nowS);
  wake_.notify_all();  // a torque request waiting for the servos gives up
}

}  // namespace ballcloth::device
