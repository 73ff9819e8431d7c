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
// Behind the profile, a drive (ServoDrive) can make the servo lose what a real bench loses
// (docs/model.md, "The simulated bench"): a first-order lag of time constant lagS between the
// profile and the horn (position(): what the servo's encoder reads), then backlash, a dead band of
// width `backlash` between the horn and the fingertip (output()): after a reversal the horn travels
// that far back before the fingertip moves. The default drive has neither, and output() is
// position().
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

struct ServoDrive {
  double lagS = 0.0;      // first-order time constant, s (>= 0; 0 = none)
  double backlash = 0.0;  // dead band width in position units (>= 0; 0 = none)
};

// A message naming the bad value, or nothing.
std::optional<std::string> validate(const ServoDrive& d);

// Register values -> profile in position units, given how many units one output turn is (4096 for
// ticks, 2 pi r for a pinion of pitch radius r in mm). Profile Velocity is in 0.229 rev/min,
// Profile Acceleration in 214.577 rev/min^2.
ServoProfile profileFromDynamixel(std::uint32_t profileVelocity, std::uint32_t profileAcceleration,
                                  double unitsPerRev);

// A message naming the bad value, or nothing (negative or non-finite limits are refused).
std::optional<std::string> validate(const ServoProfile& p);

class ServoMotion {
 public:
  // Throws std::invalid_argument when the profile or the drive does not validate.
  explicit ServoMotion(const ServoProfile& profile = {}, double position = 0.0,
                       const ServoDrive& drive = {});

  void setProfile(const ServoProfile& profile);  // throws like the constructor
  const ServoProfile& profile() const { return profile_; }

  void setGoal(double goal);
  double goal() const { return goal_; }

  // Advances by dtS (>= 0). Non-finite goals are never accepted, so the state stays finite.
  void step(double dtS);

  // Stops at once where the horn is (torque off: the follower no longer drives), velocity 0.
  void hold();
  // Teleports (calibration, tests): horn, fingertip and goal at position, velocity 0.
  void reset(double position);

  void setDrive(const ServoDrive& drive);  // throws like the constructor
  const ServoDrive& drive() const { return drive_; }

  // The horn (encoder) position, behind the profile by the lag.
  double position() const { return horn_; }
  // The fingertip, behind the horn by the backlash.
  double output() const { return output_; }
  // The profile's velocity (the commanded motion, before the lag).
  double velocity() const { return velocity_; }
  bool moving() const { return velocity_ != 0.0 || profilePosition_ != goal_ || horn_ != goal_; }

 private:
  void stepProfile(double dtS);
  void followProfile(double dtS);

  ServoProfile profile_;
  ServoDrive drive_;
  double profilePosition_;
  double velocity_ = 0.0;
  double goal_;
  double horn_;
  double output_;
};

}  // namespace ballcloth::device
