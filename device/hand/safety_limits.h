// The safety layer every Hand applies between its callers and its actuators (docs/hardware.md 7):
// travel and speed limits on the fingertip commands, an emergency-stop latch, and a watchdog that
// turns the torque off when the command stream or the IMU link falls silent.
//
// Pure and clock-free: the hand passes its own time (hand time, s) into every call, so tests drive
// it with an injected clock. A hand uses it like this, once per control tick:
//
//     zCmd = safety.limitCommand(now, desired);   // clamped; feeds the command watchdog
//     if (imu sample arrived) safety.noteImuSample(now);
//     bool torque = safety.update(now);            // false: drive nothing, torque off
//
// "Commands stop" means the hand's control loop stops issuing commands (a stalled thread, a target
// function that throws or returns non-finite values): limitCommand() with a non-finite desired
// value holds the last command and does not feed the watchdog. Silence longer than watchdogS
// (default 0.2 s, so loss is detected within 200 ms) trips it. Every trip and the emergency stop
// latch the torque off; only setTorque(true) (after clearEmergencyStop() for an emergency stop)
// re-arms. A hand that finds a fault of its own (a lost link) latches the torque off the same way
// through fault(), so torqueOffCause() names whichever watchdog or fault it was, and how long the
// silence lasted.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>

namespace ballcloth::device {

struct SafetyConfig {
  double travelMm = 20.0;         // |z_i| <= travelMm
  double maxSpeedMmPerS = 100.0;  // |dz_i/dt| of the commands
  double watchdogS = 0.2;         // command or IMU silence longer than this turns torque off
  bool requireImu = true;         // false for a hand without an IMU link (servo-only bench tests)
};

// What every hand reports (HandStatus::message) after setTorque(true) was refused because the
// emergency stop is latched, until the stop is cleared: the same words whichever hand it is.
inline constexpr std::string_view kTorqueRefusedMessage =
    "torque refused: clear the emergency stop first";

// A message naming the bad value, or nothing.
std::optional<std::string> validate(const SafetyConfig& c);

enum class SafetyTrip { kNone, kEmergencyStop, kCommandSilence, kImuSilence, kHandFault };

class SafetyLimits {
 public:
  // Throws std::invalid_argument when the config does not validate.
  explicit SafetyLimits(const SafetyConfig& config = {});

  const SafetyConfig& config() const { return config_; }

  // Where the fingertips are when the hand starts (or reconnects): the speed limit starts from
  // here, the watchdog clocks start at nowS. Torque stays as it was.
  void reset(double nowS, const Eigen::Vector2d& zMm);

  // The command to send: desired clamped to the travel, then rate-limited from the previous command
  // to maxSpeedMmPerS * (nowS - previous command time). Non-finite desired values hold the previous
  // command without feeding the watchdog.
  Eigen::Vector2d limitCommand(double nowS, const Eigen::Vector2d& desiredMm);
  void noteImuSample(double nowS);

  // Runs the watchdog at nowS; returns whether torque may be on.
  bool update(double nowS);

  // Operator torque request; setTorque(true) re-arms a tripped watchdog (clocks restart at nowS)
  // but is refused (returns false) while the emergency stop is latched.
  bool setTorque(bool on, double nowS);
  void emergencyStop();
  void clearEmergencyStop();
  // Torque off for a fault the hand found itself (a lost link): latched like a watchdog trip, with
  // cause (for a person: which fault, how long the silence was) as its torqueOffCause().
  void fault(const std::string& cause);

  bool torqueOn() const { return torqueOn_; }
  bool emergencyStopped() const { return emergencyStopped_; }
  SafetyTrip trip() const { return trip_; }
  // Why the torque is off, for a person; empty while all is well. kTorqueRefusedMessage after a
  // refused setTorque(true), until clearEmergencyStop().
  std::string message() const;
  // Why the torque is off, empty while it is on: "turned off on request", "emergency stop", a
  // watchdog with the silence it measured ("safety watchdog: no IMU sample for 215 ms (limit
  // 200 ms)") or the fault() cause. Unlike message() it stays the same until torque comes back on.
  std::string torqueOffCause() const;
  const Eigen::Vector2d& lastCommandMm() const { return lastCommandMm_; }

 private:
  SafetyConfig config_;
  Eigen::Vector2d lastCommandMm_{0, 0};
  double lastCommandS_ = 0.0;
  double lastFedS_ = 0.0;
  double lastImuS_ = 0.0;
  bool torqueOn_ = false;
  bool emergencyStopped_ = false;
  bool torqueRefused_ = false;  // setTorque(true) during the latched stop
  bool everOn_ = false;
  SafetyTrip trip_ = SafetyTrip::kNone;
  double tripSilenceS_ = 0.0;  // the silence a watchdog trip measured
  std::string faultCause_;     // kHandFault
};

}  // namespace ballcloth::device
