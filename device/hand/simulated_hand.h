// The in-process simulated hand, the embedded default: two fingertip servos (ServoMotion), the ball
// on the quasi-static model with its IMU (BallSimulator), and the safety layer, stepped by one
// thread at a fixed control rate in simulated time.
//
// Each control tick of 1 / controlRateHz: evaluate the target (fixed or TargetFunction at hand
// time), pass it through SafetyLimits, step the servos and the ball. One Sample per IMU period (1 /
// imuRateHz) goes to the queue that takeSamples() drains. timeScale sets how simulated time runs
// against the wall clock: 1 real time, X times real time, 0 as fast as it computes. At 0 the thread
// waits while fastModeLeadSamples are undrained, so simulated time never runs more than that ahead
// of the consumer (commands such as setTargets() take effect within that lead) and nothing is
// dropped. In paced modes a consumer that stops draining loses the oldest samples beyond
// maxQueuedSamples (counted in droppedFrames). Samples always carry simulated time.
//
// The paced modes follow a HandClock (hand_clock.h), the steady clock unless the constructor is
// given another: tests pass a clock they advance by hand, so pacing and watchdog timing are checked
// in exact simulated time whatever the machine's speed.
#pragma once

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

#include "device/hand/hand.h"
#include "device/hand/hand_clock.h"
#include "device/hand/hand_targets.h"
#include "device/hand/rate_meter.h"
#include "device/hand/safety_limits.h"
#include "device/hand/sample_queue.h"
#include "device/hand/simulated_hand_options.h"
#include "device/simulation/ball_simulator.h"
#include "device/simulation/servo_motion.h"

namespace ballcloth::device {

class SimulatedHand : public Hand {
 public:
  // Throws std::invalid_argument when the options do not validate.
  explicit SimulatedHand(const SimulatedHandOptions& options = {},
                         std::shared_ptr<HandClock> clock = nullptr);
  ~SimulatedHand() override;

  SimulatedHand(const SimulatedHand&) = delete;
  SimulatedHand& operator=(const SimulatedHand&) = delete;

  HandKind kind() const override { return HandKind::kSimulated; }
  std::string describe() const override;

  ConnectFailure connect() override;
  void disconnect() override;

  void setTargets(const Eigen::Vector2d& zMm) override;
  void setTargetFunction(TargetFunction f) override;
  void setTorque(bool on) override;
  void emergencyStop() override;
  void clearEmergencyStop() override;

  HandStatus status() const override;
  std::size_t takeSamples(std::vector<Sample>& out) override;
  std::size_t takeSamplesWithTruth(std::vector<Sample>& out,
                                   std::vector<std::optional<PlantTruth>>& truth) override;

  // Fault injection for tests and demos: while silent, the IMU emits nothing (as a pulled plug
  // does); the safety watchdog then turns the torque off within watchdogS.
  void setImuSilent(bool silent);
  // Changes the time scale of a running hand.
  void setTimeScale(double timeScale);
  const SimulatedHandOptions& options() const { return options_; }
  // Simulated time, s.
  double timeS() const;

 private:
  void run();
  void tick();  // one control step; mutex_ held

  SimulatedHandOptions options_;
  std::shared_ptr<HandClock> clock_;
  int ticksPerSample_ = 1;
  double dtS_ = 0.0;

  mutable std::mutex mutex_;
  std::condition_variable drained_;
  std::thread thread_;
  bool running_ = false;
  bool stopRequested_ = false;

  // Everything below is guarded by mutex_.
  std::unique_ptr<BallSimulator> ball_;
  ServoMotion servo1_, servo2_;
  SafetyLimits safety_;
  HandTargets targets_;
  long tick_ = 0;
  double simS_ = 0.0;
  bool imuSilent_ = false;
  SampleQueue queue_;
  RateMeter sampleRate_;  // in simulated time
  std::string message_;
  std::atomic<double> timeScale_{1.0};  // written under mutex_, with the anchors
  // Pacing in the timed modes: simulated time anchorSimS_ at clock time anchorClockS_.
  double anchorClockS_ = 0.0;
  double anchorSimS_ = 0.0;
};

}  // namespace ballcloth::device
