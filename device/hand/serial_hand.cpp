#include "device/hand/serial_hand.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "device/dynamixel/bus_client.h"
#include "device/dynamixel/fingertip_servos.h"
#include "device/hand/imu_frame_assembler.h"
#include "device/transport/open_transport.h"
#include "device/witmotion/baud_detect.h"
#include "device/witmotion/commands.h"
#include "device/witmotion/frame_parser.h"

namespace ballcloth::device {
namespace {

constexpr std::size_t kMaxQueuedSamples = 200000;  // about 15 min at 200 Hz undrained
// Per-attempt reply timeout and retries on the servo bus: a lost link shows within
// servoTimeoutS + 2 x 20 ms of the last good reply.
constexpr dxl::BusOptions kBusOptions{std::chrono::milliseconds(20), 1};
constexpr auto kImuReadTimeout = std::chrono::milliseconds(5);
constexpr auto kTorqueConfirmTimeout = std::chrono::milliseconds(200);
constexpr double kMinSampleSpacingS = 1e-4;

std::string portMessage(const char* what, const std::string& path, const std::string& detail) {
  return std::string(what) + " on " + path + ": " + detail;
}

}  // namespace

// The servo bus: transport, bus client and fingertip driver, rebuilt on every (re)connect.
class SerialHand::ServoLink {
 public:
  explicit ServoLink(const SerialHandOptions& o) : options_(o) {}

  // Opens the port, pings both servos and writes their position limits (torque is off after).
  std::string open() {
    close();
    auto transport = options_.transportFactory(options_.ports.servoPort);
    const TransportStatus opened = transport->open(options_.ports.servoBaud);
    if (!opened.ok()) return opened.message;
    bus_ = std::make_unique<dxl::BusClient>(std::move(transport), kBusOptions);
    servos_ = std::make_unique<dxl::FingertipServos>(*bus_, options_.calibration);
    const auto ping = servos_->ping();
    if (!ping.ok()) {
      const std::string message = "the fingertip servos do not answer (" + ping.status.message +
                                  "); check the IDs, the baud rate and the bus power";
      close();
      return message;
    }
    const double travel = options_.safety.travelMm;
    if (const auto limits = servos_->writePositionLimits(-travel, travel); !limits.ok()) {
      const std::string message = "cannot program the servo position limits: " + limits.message;
      close();
      return message;
    }
    return {};
  }
  void close() {
    servos_.reset();
    bus_.reset();
  }
  bool isOpen() const { return servos_ != nullptr; }
  dxl::FingertipServos& servos() { return *servos_; }

 private:
  const SerialHandOptions& options_;
  std::unique_ptr<dxl::BusClient> bus_;
  std::unique_ptr<dxl::FingertipServos> servos_;
};

// The IMU link: transport, frame parser and set assembler.
class SerialHand::ImuLink {
 public:
  explicit ImuLink(const SerialHandOptions& o) : options_(o) {}

  // Opens the port at baud, or auto-detects the rate when baud is 0. Returns the error, empty on
  // success; *usedBaud gets the rate in use.
  std::string open(int baud, int* usedBaud) {
    close();
    transport_ = options_.transportFactory(options_.ports.imuPort);
    const TransportStatus opened = transport_->open(baud != 0 ? baud : wit::commonBauds()[0]);
    if (!opened.ok()) {
      transport_.reset();
      return opened.message;
    }
    if (baud == 0) {
      const wit::BaudDetectResult detected = wit::detectBaud(*transport_);
      if (!detected.ok()) {
        transport_.reset();
        return detected.error;
      }
      baud = detected.baud;
    }
    *usedBaud = baud;
    parser_.reset();
    assembler_.reset();
    return {};
  }
  void close() { transport_.reset(); }
  bool isOpen() const { return transport_ != nullptr; }
  Transport& transport() { return *transport_; }
  wit::FrameParser& parser() { return parser_; }
  ImuFrameAssembler& assembler() { return assembler_; }
  long dropped() const {
    return static_cast<long>(parser_.stats().resyncs + assembler_.incompleteSets() +
                             assembler_.droppedSets());
  }

 private:
  const SerialHandOptions& options_;
  std::unique_ptr<Transport> transport_;
  wit::FrameParser parser_;  // kept across reconnects so the counters accumulate
  ImuFrameAssembler assembler_;
};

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
  if (!(o.servoTimeoutS > 0.0 && o.servoTimeoutS < 10.0)) return "servo timeout must be in (0, 10) s";
  if (!(o.reconnectIntervalS > 0.0 && o.reconnectIntervalS < 60.0)) {
    return "reconnect interval must be in (0, 60) s";
  }
  return std::nullopt;
}

namespace {
SerialHandOptions checked(SerialHandOptions o) {
  if (!o.transportFactory) o.transportFactory = makeTransport;
  if (auto e = validate(o)) throw std::invalid_argument(*e);
  return o;
}
}  // namespace

SerialHand::SerialHand(SerialHandOptions options)
    : options_(checked(std::move(options))),
      servo_(std::make_unique<ServoLink>(options_)),
      imu_(std::make_unique<ImuLink>(options_)),
      safety_(options_.safety) {}

SerialHand::~SerialHand() { disconnect(); }

std::string SerialHand::describe() const {
  return "serial hand: servos on " + options_.ports.servoPort + ", IMU on " + options_.ports.imuPort;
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
  out.insert(out.end(), std::make_move_iterator(queue_.begin()), std::make_move_iterator(queue_.end()));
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

void SerialHand::servoLoop() {
  const auto period = std::chrono::duration<double>(1.0 / options_.servoRateHz);
  auto next = std::chrono::steady_clock::now();
  double nextAttemptS = 0.0;
  double lastGoodS = timeS();
  while (!stop_) {
    const double now = timeS();
    if (!servo_->isOpen()) {
      if (now >= nextAttemptS) {
        const std::string e = servo_->open();
        nextAttemptS = now + options_.reconnectIntervalS;
        std::lock_guard lock(mutex_);
        if (e.empty()) {
          status_.servoLink = LinkState::kUp;
          status_.message = "servo bus on " + options_.ports.servoPort + " is back; torque stays off until turned on";
          servoTorqueOn_ = false;
          safety_.reset(now, lastPresentMm_);
          lastGoodS = now;
        }
      }
    } else {
      servoTick(now);
      const double after = timeS();  // a failing tick takes the bus timeouts
      std::lock_guard lock(mutex_);
      if (status_.servoLink == LinkState::kUp) {
        lastGoodS = after;
      } else if (status_.servoLink == LinkState::kConnecting &&
                 after - lastGoodS > options_.servoTimeoutS) {
        noteLoss(status_.servoLink,
                 portMessage("servo bus", options_.ports.servoPort,
                             "no reply for " + std::to_string(int((after - lastGoodS) * 1000)) + " ms"),
                 after);
        servoTorqueOn_ = false;
        servo_->close();
      }
    }
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
    std::unique_lock lock(mutex_);
    wake_.wait_until(lock, next, [this] { return stop_.load() || torqueRequestPending_; });
    torqueRequestPending_ = false;
    if (std::chrono::steady_clock::now() > next + std::chrono::seconds(1)) next = std::chrono::steady_clock::now();
  }
}

// One control step. A failed exchange moves the link from kUp to kConnecting ("in doubt");
// servoLoop() declares it lost once in doubt for longer than servoTimeoutS, or at once when the
// transport itself failed.
void SerialHand::servoTick(double nowS) {
  HandTargets targets;  // copied out, so the caller's function runs without the lock
  {
    std::lock_guard lock(mutex_);
    targets = targets_;
  }
  // A throwing function gives NaN: holds the command and starves the watchdog.
  const Eigen::Vector2d desired = targets.desiredAt(nowS);
  Eigen::Vector2d cmd;
  bool allowed = false;
  bool torqueNow = false;
  {
    std::lock_guard lock(mutex_);
    cmd = safety_.limitCommand(nowS, desired);
    allowed = safety_.update(nowS);
    lastCmdMm_ = cmd;
    torqueNow = servoTorqueOn_;
  }
  dxl::FingertipServos& servos = servo_->servos();
  auto fail = [&](const dxl::BusStatus& s) {
    std::lock_guard lock(mutex_);
    if (s.error == dxl::BusError::kTransport) {
      noteLoss(status_.servoLink, portMessage("servo bus", options_.ports.servoPort, s.message), nowS);
      servoTorqueOn_ = false;
      servo_->close();
    } else if (status_.servoLink == LinkState::kUp) {
      status_.servoLink = LinkState::kConnecting;
    }
  };
  if (allowed != torqueNow) {
    // Torque on: the servo holds its present position first, so the goal goes out right after.
    const dxl::BusStatus s = servos.setTorque(allowed);
    if (!s.ok()) return fail(s);
    {
      std::lock_guard lock(mutex_);
      servoTorqueOn_ = allowed;
      torqueNow = allowed;
    }
    wake_.notify_all();
  }
  if (torqueNow) {
    if (const dxl::BusStatus s = servos.setGoalsMm(cmd); !s.ok()) return fail(s);
  }
  const auto present = servos.presentMm();
  if (!present.ok()) return fail(present.status);
  std::lock_guard lock(mutex_);
  lastPresentMm_ = present.value;
  if (status_.servoLink != LinkState::kUp) {
    status_.servoLink = LinkState::kUp;
  }
}

// The IMU's output interval, measured over the last second's sets (not their count, so that it is
// right from the second set on); 0 while unknown. mutex_ held.
double SerialHand::sampleIntervalS() const {
  const std::size_t n = recentSampleS_.size();
  return n >= 2 ? (recentSampleS_.back() - recentSampleS_.front()) / double(n - 1) : 0.0;
}

void SerialHand::imuLoop() {
  std::array<std::uint8_t, 512> buf{};
  std::vector<wit::Frame> frames;
  std::vector<ImuFrameSet> sets;
  double lastFrameS = timeS();
  double nextAttemptS = 0.0;
  while (!stop_) {
    const double now = timeS();
    if (!imu_->isOpen()) {
      if (now < nextAttemptS) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        continue;
      }
      int baud = 0;
      const std::string e = imu_->open(imuBaud_.load(), &baud);
      nextAttemptS = timeS() + options_.reconnectIntervalS;
      if (!e.empty()) continue;
      lastFrameS = timeS();
      std::lock_guard lock(mutex_);
      // A lost link stays reported lost until frames flow again: an open port proves nothing.
      if (status_.imuLink != LinkState::kLost) status_.imuLink = LinkState::kConnecting;
      continue;
    }
    const IoResult r = imu_->transport().read(buf, kImuReadTimeout);
    const double t = timeS();
    if (!r.ok()) {
      const std::string why = imu_->transport().lastError().message;
      imu_->close();
      std::lock_guard lock(mutex_);
      noteLoss(status_.imuLink, portMessage("IMU", options_.ports.imuPort, why), t);
      continue;
    }
    frames.clear();
    imu_->parser().feed(std::span<const std::uint8_t>(buf.data(), r.bytes), frames);
    sets.clear();
    for (const wit::Frame& frame : frames) {
      if (auto set = imu_->assembler().add(frame)) sets.push_back(*set);
    }
    if (!frames.empty()) lastFrameS = t;
    std::lock_guard lock(mutex_);
    const double interval = sampleIntervalS();
    for (std::size_t k = 0; k < sets.size(); ++k) {
      // Sets that arrive together (the reader was late) were sent an interval apart: date them so,
      // and never at or before the previous sample, so time stays strictly increasing.
      const double tS = std::max(t - double(sets.size() - 1 - k) * interval, lastSampleS_ + kMinSampleSpacingS);
      Sample s;
      s.tS = tS;
      s.zCmdMm = lastCmdMm_;
      s.zMm = lastPresentMm_;
      s.gyroDps = sets[k].gyroDps;
      s.accG = sets[k].accG;
      s.anglesDeg = sets[k].anglesDeg;
      s.hasImu = true;
      if (queue_.size() < kMaxQueuedSamples) queue_.push_back(s);
      safety_.noteImuSample(t);
      lastSampleS_ = tS;
      recentSampleS_.push_back(tS);
      while (!recentSampleS_.empty() && recentSampleS_.front() < tS - 1.0) recentSampleS_.pop_front();
      if (status_.imuLink != LinkState::kUp) status_.imuLink = LinkState::kUp;
    }
    status_.droppedFrames = imu_->dropped();
    // A sensor that sends frames in bursts at a low rate gets 2.5 periods before it counts as lost.
    const double timeout = std::max(options_.imuTimeoutS, 2.5 * interval);
    if (t - lastFrameS > timeout && status_.imuLink != LinkState::kLost) {
      noteLoss(status_.imuLink,
               portMessage("IMU", options_.ports.imuPort,
                           "no frames for " + std::to_string(int((t - lastFrameS) * 1000)) + " ms"),
               t);
      imu_->close();
    }
  }
}

}  // namespace ballcloth::device
