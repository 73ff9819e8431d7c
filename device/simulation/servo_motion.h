// A fingertip position follower that moves like a Dynamixel X servo in position mode with a
// velocity-based profile (Profile Velocity / Profile Acceleration, control table 112 / 108 of
// docs/hardware.md): a trapezoidal velocity profile towards the goal, re-planned whenever the goal
// changes mid-motion, stepped in time.
//
// Each step is time-optimal under |v| <= vMax, |a| <= aMax: accelerate towards the goal while the
// braking distance v^2 / (2 aMax) is shorter than the remaining distance, otherwise brake; land on
// the goal exactly when it is reachable within the step. A limit of 0 means unlimited (as Profile
// Velocity 0 / Profile Acceleration 0 do on the servo).
//
// Units are the caller's: mm for the simulated hand, encoder ticks for the protocol-true servo
// emulation. profileFromDynamixel() converts the register values.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace ballcloth::device {

struct ServoProfile {
  double maxVelocity = 0.0;      // units/s, 0 = unlimited
  double maxAcceleration = 0.0;  // units/s^2, 0 = unlimited
};

// Register values -> profile in position units, given how many units one output turn is (4096 for
// ticks, 2 pi r for a pinion of pitch radius r in mm). Profile Velocity is in 0.229 rev/min,
// Profile Acceleration in 214.577 rev/min^2.
ServoProfile profileFromDynamixel(std::uint32_t profileVelocity, std::uint32_t profileAcceleration,
                                  double unitsPerRev);

// A message naming the bad value, or nothing (negative or non-finite limits are refused).
std::optional<std::string> validate(const ServoProfile& p);

class ServoMotion {
 public:
  // Throws std::invalid_argument when the profile does not validate.
  explicit ServoMotion(const ServoProfile& profile = {}, double position = 0.0);

  void setProfile(const ServoProfile& profile);  // throws like the constructor
  const ServoProfile& profile() const { return profile_; }

  void setGoal(double goal);
  double goal() const { return goal_; }

  // Advances by dtS (>= 0). Non-finite goals are never accepted, so the state stays finite.
  void step(double dtS);

  // Stops at once where it is (torque off: the follower no longer drives), velocity 0.
  void hold();
  // Teleports (calibration, tests): position set, velocity 0, goal = position.
  void reset(double position);

  double position() const { return position_; }
  double velocity() const { return velocity_; }
  bool moving() const { return velocity_ != 0.0 || position_ != goal_; }

 private:
  ServoProfile profile_;
  double position_;
  double velocity_ = 0.0;
  double goal_;
};

}  // namespace ballcloth::device
