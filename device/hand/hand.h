// The Hand seam: the one interface through which the app and the CLI drive a hand, whatever kind it
// is (serial bench hand, simulated hand, replay of a recorded session). Safety limits are enforced
// behind this interface, so no caller can bypass them.
//
// Blocking: a GUI calls these from its UI thread, so each call says how long it may take.
// connect() and disconnect() may block (opening ports, pinging servos, joining threads: up to a
// few seconds on the serial hand). setTorque() and emergencyStop() wait for the serial hand's
// servos to confirm, up to 200 ms; on the simulated and replay hands they return at once. Every
// other call (targets, status(), takeSamples(), kind(), describe(), clearEmergencyStop()) takes
// only a short internal lock and never waits for a device, the disk or another thread's I/O.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "device/hand/connect_failure.h"
#include "device/hand/plant_truth.h"
#include "device/hand/sample.h"

namespace ballcloth::device {

class Playback;

enum class HandKind { kSerial, kSimulated, kReplay };

enum class LinkState { kDisconnected, kConnecting, kUp, kLost };

struct HandStatus {
  LinkState servoLink = LinkState::kDisconnected;
  LinkState imuLink = LinkState::kDisconnected;
  bool torqueOn = false;
  bool emergencyStopped = false;
  double sampleRateHz = 0.0;  // measured over the last second
  double lastSampleAgeS = 0.0;
  long droppedFrames = 0;  // IMU frames lost to bad checksums, gaps or overruns
  std::string message;     // the latest warning or error for a person, empty when all is well
  // Why the torque is off, empty while it is on: "turned off on request", "emergency stop", or the
  // watchdog or fault that cut it and how long the silence was (e.g. "safety watchdog: no IMU
  // sample for 215 ms (limit 200 ms)"). Stays until the torque is on again, unlike message.
  std::string torqueOffCause;
};

// Fingertip targets as a function of hand time: the hand evaluates it at its own control rate, so
// simulated hands running faster than real time and serial hands see the same trajectory.
using TargetFunction = std::function<Eigen::Vector2d(double tS)>;

class Hand {
 public:
  virtual ~Hand() = default;

  // For logs and tests. Code above the seam never branches on it: what it needs from a kind of
  // hand is a capability on this interface (playback() below).
  virtual HandKind kind() const = 0;
  virtual std::string describe() const = 0;

  // The timeline of a hand that plays a recording (device/hand/playback.h); nullptr on a live hand,
  // which has no position to seek. Owned by the hand and valid as long as it is.
  virtual Playback* playback() { return nullptr; }

  // Opens links / starts threads. Returns why it failed (ok() on success). Blocks: the serial
  // hand opens both ports, detects the IMU's baud rate and talks to the servos (seconds at most).
  virtual ConnectFailure connect() = 0;
  // Stops the threads and closes the links; blocks until they have (the serial hand also turns the
  // servos' torque off, one bus exchange).
  virtual void disconnect() = 0;

  // Fixed fingertip targets (z1, z2) in mm, clamped to the travel and speed limits. Never blocks.
  virtual void setTargets(const Eigen::Vector2d& zMm) = 0;
  // A trajectory of targets; replaces any fixed target until setTargets() is called. Never blocks;
  // f runs on the hand's own thread.
  virtual void setTargetFunction(TargetFunction f) = 0;
  // The serial hand waits for the servos to confirm, up to 200 ms, so that status() right after
  // tells the truth; the other hands return at once.
  virtual void setTorque(bool on) = 0;
  // Torque off at once; the hand stays stopped until clearEmergencyStop(). Blocks like setTorque().
  virtual void emergencyStop() = 0;
  // Never blocks; the torque stays off until setTorque(true).
  virtual void clearEmergencyStop() = 0;

  // Never blocks.
  virtual HandStatus status() const = 0;
  // Moves every sample received since the last call to the end of out; returns how many.
  // Thread-safe; never blocks. The queue behind it holds a bounded number of samples; beyond that
  // the oldest go, counted in HandStatus::droppedFrames.
  virtual std::size_t takeSamples(std::vector<Sample>& out) = 0;
  // takeSamples(), and for each sample taken one entry in truth: what a simulated plant knew of
  // the ball at that instant (plant_truth.h), or none (a real bench, a replay of a session that
  // recorded none). For the recorder and the views only; what controls or estimates takes the
  // Sample alone. Never blocks.
  virtual std::size_t takeSamplesWithTruth(std::vector<Sample>& out,
                                           std::vector<std::optional<PlantTruth>>& truth) {
    const std::size_t n = takeSamples(out);
    truth.resize(truth.size() + n);
    return n;
  }
};

}  // namespace ballcloth::device
