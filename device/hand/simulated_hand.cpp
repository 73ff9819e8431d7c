#include "device/hand/simulated_hand.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ballcloth::device {

std::optional<std::string> validate(const SimulatedHandOptions& o) {
  if (auto e = model::validate(o.params)) return e;
  if (auto e = validate(o.imu)) return e;
  if (auto e = validate(o.servo)) return e;
  if (auto e = validate(o.safety)) return e;
  if (!std::isfinite(o.imuRateHz) || o.imuRateHz < 1.0 || o.imuRateHz > 1000.0) {
    return "simulated hand: IMU rate must be in [1, 1000] Hz, got " + std::to_string(o.imuRateHz);
  }
  if (!std::isfinite(o.controlRateHz) || o.controlRateHz < o.imuRateHz ||
      o.controlRateHz > 20000.0) {
    return "simulated hand: control rate must be in [IMU rate, 20000] Hz, got " +
           std::to_string(o.controlRateHz);
  }
  if (!std::isfinite(o.timeScale) || o.timeScale < 0.0) {
    return "simulated hand: time scale must be >= 0 (0 = as fast as it computes), got " +
           std::to_string(o.timeScale);
  }
  if (o.maxQueuedSamples < 1 || o.fastModeLeadSamples < 1) {
    return "simulated hand: maxQueuedSamples and fastModeLeadSamples must be at least 1";
  }
  if (auto e = validate(benchModelOf(o))) return e;
  if (auto e = model::validate(benchParams(o.params, o.bench))) return "bench model: " + *e;
  return std::nullopt;
}

namespace {
const SimulatedHandOptions& checked(const SimulatedHandOptions& o) {
  if (auto e = validate(o)) throw std::invalid_argument(*e);
  return o;
}

ServoDrive servoDrive(const BenchModel& b) { return ServoDrive{b.servoLagS, b.backlashMm}; }
}  // namespace

SimulatedHand::SimulatedHand(const SimulatedHandOptions& options, std::shared_ptr<HandClock> clock)
    : options_(checked(options)),
      clock_(clock ? std::move(clock) : steadyHandClock()),
      servo1_(options.servo, 0.0, servoDrive(options.bench)),
      servo2_(options.servo, 0.0, servoDrive(options.bench)),
      safety_(options.safety),
      queue_(options.maxQueuedSamples) {
  ticksPerSample_ = static_cast<int>(std::ceil(options.controlRateHz / options.imuRateHz - 1e-9));
  dtS_ = 1.0 / (options.imuRateHz * ticksPerSample_);
  timeScale_ = options.timeScale;
}

SimulatedHand::~SimulatedHand() { disconnect(); }

std::string SimulatedHand::describe() const {
  std::ostringstream s;
  s << "simulated hand (a " << options_.params.a << " mm, A " << options_.params.A << " mm, R "
    << options_.params.R << " mm; IMU " << options_.imuRateHz << " Hz, rolling efficiency "
    << options_.imu.rollingEfficiency;
  if (options_.bench.preset != "ideal") s << "; bench model " << options_.bench.preset;
  if (options_.bench.preset.rfind("paper", 0) == 0) s << ", a calibrated model, not data";
  s << ")";
  return s.str();
}

ConnectFailure SimulatedHand::connect() {
  std::lock_guard lock(mutex_);
  if (running_) return {};
  if (!ball_) {
    try {
      ball_ = std::make_unique<BallSimulator>(benchParams(options_.params, options_.bench),
                                              options_.imu);
    } catch (const NoStartEquilibrium& e) {
      ConnectFailure f = connectFailure(ConnectFailureCode::kNoEquilibrium, {}, e.what());
      f.noEquilibrium = e.why;
      return f;
    } catch (const std::exception& e) {
      return connectFailure(ConnectFailureCode::kInvalidOptions, {}, e.what());
    }
    servo1_.reset(0.0);
    servo2_.reset(0.0);
    safety_.reset(simS_, Eigen::Vector2d::Zero());
    if (options_.torqueOnConnect) safety_.setTorque(true, simS_);
  } else {
    // Reconnect: the clocks restart, the ball stays where it was.
    safety_.reset(simS_, Eigen::Vector2d(servo1_.position(), servo2_.position()));
  }
  stopRequested_ = false;
  running_ = true;
  anchorClockS_ = clock_->nowS();  // before the thread starts: its pacing counts from connect()
  anchorSimS_ = simS_;
  thread_ = std::thread([this] { run(); });
  return {};
}

void SimulatedHand::disconnect() {
  {
    std::lock_guard lock(mutex_);
    if (!running_) return;
    stopRequested_ = true;
  }
  drained_.notify_all();
  thread_.join();
  std::lock_guard lock(mutex_);
  running_ = false;
}

void SimulatedHand::setTargets(const Eigen::Vector2d& zMm) {
  std::lock_guard lock(mutex_);
  targets_.setFixed(zMm);
}

void SimulatedHand::setTargetFunction(TargetFunction f) {
  std::lock_guard lock(mutex_);
  targets_.setFunction(std::move(f));
}

// A refusal (emergency stop latched) shows in status().message through the safety layer.
void SimulatedHand::setTorque(bool on) {
  std::lock_guard lock(mutex_);
  safety_.setTorque(on, simS_);
}

void SimulatedHand::emergencyStop() {
  std::lock_guard lock(mutex_);
  safety_.emergencyStop();
  servo1_.hold();
  servo2_.hold();
}

void SimulatedHand::clearEmergencyStop() {
  std::lock_guard lock(mutex_);
  safety_.clearEmergencyStop();
}

void SimulatedHand::setImuSilent(bool silent) {
  std::lock_guard lock(mutex_);
  imuSilent_ = silent;
}

void SimulatedHand::setTimeScale(double timeScale) {
  if (!(std::isfinite(timeScale) && timeScale >= 0.0)) return;
  {
    // Re-anchored here rather than when the thread notices, so the new scale counts from this
    // call whenever the thread wakes.
    std::lock_guard lock(mutex_);
    timeScale_ = timeScale;
    anchorClockS_ = clock_->nowS();
    anchorSimS_ = simS_;
  }
  drained_.notify_all();
}

double SimulatedHand::timeS() const {
  std::lock_guard lock(mutex_);
  return simS_;
}

HandStatus SimulatedHand::status() const {
  std::lock_guard lock(mutex_);
  HandStatus s;
  s.servoLink = running_ ? LinkState::kUp : LinkState::kDisconnected;
  s.imuLink = !running_ ? LinkState::kDisconnected : imuSilent_ ? LinkState::kLost : LinkState::kUp;
  s.torqueOn = safety_.torqueOn();
  s.emergencyStopped = safety_.emergencyStopped();
  s.sampleRateHz = sampleRate_.rateHz(simS_);
  s.lastSampleAgeS = sampleRate_.ageS(simS_);
  s.droppedFrames = queue_.dropped();
  s.torqueOffCause = safety_.torqueOffCause();
  s.message = safety_.message();
  if (s.message.empty()) s.message = message_;
  return s;
}

std::size_t SimulatedHand::takeSamples(std::vector<Sample>& out) {
  std::size_t n = 0;
  {
    // Under mutex_ so that the fast mode's wait for a drain (run()) cannot miss this one.
    std::lock_guard lock(mutex_);
    n = queue_.takeAll(out);
  }
  drained_.notify_all();
  return n;
}

std::size_t SimulatedHand::takeSamplesWithTruth(std::vector<Sample>& out,
                                                std::vector<std::optional<PlantTruth>>& truth) {
  std::size_t n = 0;
  {
    std::lock_guard lock(mutex_);
    n = queue_.takeAll(out, truth);
  }
  drained_.notify_all();
  return n;
}

void SimulatedHand::tick() {
  // A failing target function gives no command this tick: the watchdog turns the torque off if it
  // keeps failing.
  const Eigen::Vector2d desired = targets_.desiredAt(simS_, &message_);
  const Eigen::Vector2d command = safety_.limitCommand(simS_, desired);
  if (safety_.update(simS_)) {
    servo1_.setGoal(command.x());
    servo2_.setGoal(command.y());
  } else {
    servo1_.hold();
    servo2_.hold();
  }
  servo1_.step(dtS_);
  servo2_.step(dtS_);
  ++tick_;
  simS_ = static_cast<double>(tick_) * dtS_;  // no drift from summing dt

  // The servos report their horns; the ball lies on the fingertips, behind them by the backlash.
  const Eigen::Vector2d z(servo1_.position(), servo2_.position());
  const Eigen::Vector2d fingertips(servo1_.output(), servo2_.output());
  if (!ball_->step(dtS_, fingertips)) message_ = ball_->lastError();

  if (tick_ % ticksPerSample_ != 0) return;
  const ImuReading imu =
      ball_->readImu();  // read even when silent, so the gyro window stays one period
  if (imuSilent_) return;
  safety_.noteImuSample(simS_);
  Sample s;
  s.tS = simS_;
  s.zCmdMm = command;
  s.zMm = z;
  s.gyroDps = imu.gyroDps;
  s.accG = imu.accG;
  s.anglesDeg = imu.anglesDeg;
  s.hasImu = true;
  queue_.push(s, ball_->truth());
  sampleRate_.note(simS_);
}

void SimulatedHand::run() {
  std::unique_lock lock(mutex_);
  while (!stopRequested_) {
    const double scale = timeScale_;
    if (scale == 0.0) {
      // As fast as it computes, but never more than fastModeLeadSamples ahead of the consumer.
      const std::size_t lead = std::min(options_.maxQueuedSamples, options_.fastModeLeadSamples);
      if (queue_.size() >= lead) {
        drained_.wait(lock, [this, lead] {
          return stopRequested_ || queue_.size() < lead || timeScale_ != 0.0;
        });
        continue;
      }
      for (int i = 0; i < ticksPerSample_; ++i) tick();
      continue;
    }
    // Real or scaled time: catch up to the wall clock, then sleep until the next sample is due.
    const double simNow = anchorSimS_ + (clock_->nowS() - anchorClockS_) * scale;
    int guard = 0;
    while (simS_ + 0.5 * dtS_ < simNow && guard++ < 100000) tick();
    const double nextSampleS =
        static_cast<double>((tick_ / ticksPerSample_ + 1) * ticksPerSample_) * dtS_;
    // One wait; the loop re-reads the clock, so an early or spurious wakeup only costs a turn.
    if (!stopRequested_ && timeScale_ == scale) {
      clock_->waitUntil(lock, drained_, anchorClockS_ + (nextSampleS - anchorSimS_) / scale);
    }
  }
}

}  // namespace ballcloth::device
