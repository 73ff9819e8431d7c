// A Hand that plays a recorded session back (docs/hardware.md 8): the samples come out in recorded
// order, paced by the recording's own time stamps at a playback speed of 0.1x..10x, paused, stepped
// one sample at a time, or moved with seek(). It has no actuators: targets and torque are ignored
// (torque reads off), the emergency stop pauses playback and latches like on a real hand, and a
// torque request during it is refused with the words every hand uses (kTorqueRefusedMessage).
//
// No thread: takeSamples() advances the playback position by the wall time elapsed since the last
// call times the speed, and hands out every sample up to there. The clock is injectable for tests.
// A seek (or reaching the end and seeking back) starts a new run of samples: generation() counts
// them so a consumer knows to clear its plots. The timeline is its Playback, which playback()
// hands out, so callers never need to know that they hold a ReplayHand.
#pragma once

#include <functional>
#include <mutex>
#include <utility>

#include "device/hand/hand.h"
#include "device/hand/playback.h"
#include "device/recording/session_reader.h"

namespace ballcloth::device {

class ReplayHand : public Hand, public Playback {
 public:
  using Clock = std::function<double()>;  // wall time, s, monotonic

  static constexpr double kMinSpeed = 0.1;
  static constexpr double kMaxSpeed = 10.0;

  // The session must be ok. clock defaults to std::chrono::steady_clock. Starts paused at the first
  // sample.
  explicit ReplayHand(RecordedSession session, Clock clock = {});

  HandKind kind() const override { return HandKind::kReplay; }
  std::string describe() const override;
  Playback* playback() override { return this; }
  ConnectFailure connect() override;
  void disconnect() override;
  void setTargets(const Eigen::Vector2d& zMm) override;
  void setTargetFunction(TargetFunction f) override;
  void setTorque(bool on) override;
  void emergencyStop() override;
  void clearEmergencyStop() override;
  HandStatus status() const override;
  std::size_t takeSamples(std::vector<Sample>& out) override;
  // The recorded truth of a simulated session (its *_true columns), none for a bench session.
  std::size_t takeSamplesWithTruth(std::vector<Sample>& out,
                                   std::vector<std::optional<PlantTruth>>& truth) override;

  void play() override;
  void pause() override;
  void step() override;
  void stepBack(double shownTimeS) override;
  void seek(double tS) override;
  void setSpeed(double speed) override;
  double speed() const override;
  bool playing() const override;
  double positionS() const override;
  double durationS() const override;
  long sampleCount() const override { return static_cast<long>(session_.samples.rows.size()); }
  long generation() const override;
  std::size_t takeRows(std::vector<SessionRow>& out) override;

  const RecordedSession& session() const { return session_; }
  const SessionManifest& manifest() const override { return session_.manifest; }
  // Index of the last row at or before tS (0 when before the first), for views that show a row.
  std::size_t rowIndexAt(double tS) const;

 private:
  void advanceLocked();
  void seekLocked(double tS);
  // Advances the head and returns the rows [first, last) due since the last take.
  std::pair<std::size_t, std::size_t> takeLocked();
  double durationEndS() const;  // time stamp of the last row

  RecordedSession session_;
  Clock clock_;
  mutable std::mutex mutex_;
  bool connected_ = false;
  bool playing_ = false;
  bool emergencyStopped_ = false;
  bool torqueRefused_ = false;
  double speed_ = 1.0;
  double positionS_ = 0.0;  // recording time of the playback head
  std::size_t next_ = 0;    // next row to emit
  long pendingSteps_ = 0;
  double lastWallS_ = 0.0;
  long generation_ = 0;
};

}  // namespace ballcloth::device
