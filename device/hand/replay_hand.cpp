#include "device/hand/replay_hand.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "device/hand/safety_limits.h"

namespace ballcloth::device {

namespace {
double steadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

ReplayHand::ReplayHand(RecordedSession session, Clock clock)
    : session_(std::move(session)), clock_(clock ? std::move(clock) : Clock(steadySeconds)) {
  if (!session_.ok)
    throw std::invalid_argument("replay: the session did not load: " + session_.error);
  const auto& rows = session_.samples.rows;
  positionS_ = rows.empty() ? 0.0 : rows.front().sample.tS;
}

std::string ReplayHand::describe() const {
  return "replay of " + session_.dir.string() + " (" +
         std::to_string(session_.samples.rows.size()) + " samples)";
}

ConnectFailure ReplayHand::connect() {
  std::lock_guard lock(mutex_);
  connected_ = true;
  lastWallS_ = clock_();
  return {};
}

void ReplayHand::disconnect() {
  std::lock_guard lock(mutex_);
  connected_ = false;
  playing_ = false;
}

// A recording cannot be steered: the commands a live hand would take are accepted and ignored.
void ReplayHand::setTargets(const Eigen::Vector2d&) {}
void ReplayHand::setTargetFunction(TargetFunction) {}

void ReplayHand::setTorque(bool on) {
  std::lock_guard lock(mutex_);
  if (on && emergencyStopped_) torqueRefused_ = true;
}

void ReplayHand::emergencyStop() {
  std::lock_guard lock(mutex_);
  emergencyStopped_ = true;
  playing_ = false;
}

void ReplayHand::clearEmergencyStop() {
  std::lock_guard lock(mutex_);
  emergencyStopped_ = false;
  torqueRefused_ = false;
}

HandStatus ReplayHand::status() const {
  std::lock_guard lock(mutex_);
  HandStatus s;
  const LinkState link = connected_ ? LinkState::kUp : LinkState::kDisconnected;
  s.servoLink = link;
  s.imuLink = link;
  s.torqueOn = false;
  s.emergencyStopped = emergencyStopped_;
  const double durationS =
      session_.samples.rows.empty()
          ? 0.0
          : session_.samples.rows.back().sample.tS - session_.samples.rows.front().sample.tS;
  const double n = static_cast<double>(session_.samples.rows.size());
  s.sampleRateHz = durationS > 0.0 && playing_ ? (n - 1.0) / durationS * speed_ : 0.0;
  if (session_.manifest.summary) s.droppedFrames = session_.manifest.summary->droppedFrames;
  s.message = torqueRefused_ ? std::string(kTorqueRefusedMessage) : session_.samples.note;
  return s;
}

void ReplayHand::advanceLocked() {
  const double now = clock_();
  const double elapsed = std::max(0.0, now - lastWallS_);
  lastWallS_ = now;
  if (playing_ && connected_) {
    positionS_ = std::min(positionS_ + elapsed * speed_, durationEndS());
    if (positionS_ >= durationEndS()) playing_ = false;
  }
}

double ReplayHand::durationEndS() const {
  return session_.samples.rows.empty() ? 0.0 : session_.samples.rows.back().sample.tS;
}

std::pair<std::size_t, std::size_t> ReplayHand::takeLocked() {
  advanceLocked();
  const auto& rows = session_.samples.rows;
  const std::size_t first = next_;
  while (next_ < rows.size() &&
         (rows[next_].sample.tS <= positionS_ + 1e-12 || pendingSteps_ > 0)) {
    if (pendingSteps_ > 0) {
      --pendingSteps_;
      positionS_ = std::max(positionS_, rows[next_].sample.tS);
    }
    ++next_;
  }
  pendingSteps_ = 0;
  return {first, next_};
}

std::size_t ReplayHand::takeSamples(std::vector<Sample>& out) {
  std::lock_guard lock(mutex_);
  const auto [first, last] = takeLocked();
  for (std::size_t i = first; i < last; ++i) out.push_back(session_.samples.rows[i].sample);
  return last - first;
}

std::size_t ReplayHand::takeSamplesWithTruth(std::vector<Sample>& out,
                                             std::vector<std::optional<PlantTruth>>& truth) {
  std::lock_guard lock(mutex_);
  const auto [first, last] = takeLocked();
  for (std::size_t i = first; i < last; ++i) {
    out.push_back(session_.samples.rows[i].sample);
    truth.push_back(session_.samples.rows[i].truth);
  }
  return last - first;
}

std::size_t ReplayHand::takeRows(std::vector<SessionRow>& out) {
  std::lock_guard lock(mutex_);
  const auto [first, last] = takeLocked();
  const auto& rows = session_.samples.rows;
  out.insert(out.end(), rows.begin() + static_cast<std::ptrdiff_t>(first),
             rows.begin() + static_cast<std::ptrdiff_t>(last));
  return last - first;
}

void ReplayHand::play() {
  std::lock_guard lock(mutex_);
  advanceLocked();
  if (next_ >= session_.samples.rows.size()) return;  // at the end: seek back first
  playing_ = !emergencyStopped_;
}

void ReplayHand::pause() {
  std::lock_guard lock(mutex_);
  advanceLocked();
  playing_ = false;
}

void ReplayHand::step() {
  std::lock_guard lock(mutex_);
  advanceLocked();
  playing_ = false;
  ++pendingSteps_;
}

void ReplayHand::seek(double tS) {
  std::lock_guard lock(mutex_);
  advanceLocked();
  seekLocked(tS);
}

void ReplayHand::seekLocked(double tS) {
  const auto& rows = session_.samples.rows;
  if (rows.empty() || !std::isfinite(tS)) return;
  const double t = std::clamp(tS, rows.front().sample.tS, rows.back().sample.tS);
  next_ = static_cast<std::size_t>(
      std::lower_bound(rows.begin(), rows.end(), t - 1e-12,
                       [](const SessionRow& r, double v) { return r.sample.tS < v; }) -
      rows.begin());
  positionS_ = t;
  pendingSteps_ = 0;
  ++generation_;
}

void ReplayHand::stepBack(double shownTimeS) {
  std::lock_guard lock(mutex_);
  advanceLocked();
  const auto& rows = session_.samples.rows;
  if (rows.empty() || !std::isfinite(shownTimeS)) return;
  const std::size_t i = rowIndexAt(shownTimeS);
  seekLocked(rows[i > 0 ? i - 1 : 0].sample.tS);
  playing_ = false;
  ++pendingSteps_;
}

void ReplayHand::setSpeed(double speed) {
  std::lock_guard lock(mutex_);
  advanceLocked();
  if (std::isfinite(speed)) speed_ = std::clamp(speed, kMinSpeed, kMaxSpeed);
}

double ReplayHand::speed() const {
  std::lock_guard lock(mutex_);
  return speed_;
}

bool ReplayHand::playing() const {
  std::lock_guard lock(mutex_);
  return playing_;
}

double ReplayHand::positionS() const {
  std::lock_guard lock(mutex_);
  return positionS_;
}

double ReplayHand::durationS() const {
  std::lock_guard lock(mutex_);
  return durationEndS();
}

long ReplayHand::generation() const {
  std::lock_guard lock(mutex_);
  return generation_;
}

std::size_t ReplayHand::rowIndexAt(double tS) const {
  const auto& rows = session_.samples.rows;
  const auto it = std::upper_bound(rows.begin(), rows.end(), tS,
                                   [](double v, const SessionRow& r) { return v < r.sample.tS; });
  return it == rows.begin() ? 0 : static_cast<std::size_t>(it - rows.begin()) - 1;
}

}  // namespace ballcloth::device
