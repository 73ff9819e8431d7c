#include "device/simulation/servo_motion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ballcloth::device {

namespace {
constexpr double kRevPerMinPerProfileVelocity = 0.229;  // Profile Velocity unit, rev/min
constexpr double kRevPerMin2PerProfileAccel = 214.577;  // Profile Acceleration unit, rev/min^2
// Long steps are split so that braking lands on the goal within a small fraction of a unit.
constexpr double kMaxSubstepS = 1e-3;

double limitOrInfinity(double limit) {
  return limit > 0.0 ? limit : std::numeric_limits<double>::infinity();
}
}  // namespace

ServoProfile profileFromDynamixel(std::uint32_t profileVelocity, std::uint32_t profileAcceleration,
                                  double unitsPerRev) {
  ServoProfile p;
  p.maxVelocity = profileVelocity * kRevPerMinPerProfileVelocity / 60.0 * unitsPerRev;
  p.maxAcceleration = profileAcceleration * kRevPerMin2PerProfileAccel / 3600.0 * unitsPerRev;
  return p;
}

std::optional<std::string> validate(const ServoProfile& p) {
  if (!std::isfinite(p.maxVelocity) || p.maxVelocity < 0.0) {
    return "servo profile: maxVelocity must be finite and >= 0 (0 = unlimited), got " +
           std::to_string(p.maxVelocity);
  }
  if (!std::isfinite(p.maxAcceleration) || p.maxAcceleration < 0.0) {
    return "servo profile: maxAcceleration must be finite and >= 0 (0 = unlimited), got " +
           std::to_string(p.maxAcceleration);
  }
  return std::nullopt;
}

std::optional<std::string> validate(const ServoDrive& d) {
  if (!std::isfinite(d.lagS) || d.lagS < 0.0) {
    return "servo drive: lag must be finite and >= 0 s, got " + std::to_string(d.lagS);
  }
  if (!std::isfinite(d.backlash) || d.backlash < 0.0) {
    return "servo drive: backlash must be finite and >= 0, got " + std::to_string(d.backlash);
  }
  return std::nullopt;
}

ServoMotion::ServoMotion(const ServoProfile& profile, double position, const ServoDrive& drive)
    : profilePosition_(position), goal_(position), horn_(position), output_(position) {
  setProfile(profile);
  setDrive(drive);
  if (!std::isfinite(position)) throw std::invalid_argument("servo: start position must be finite");
}

void ServoMotion::setProfile(const ServoProfile& profile) {
  if (auto error = validate(profile)) throw std::invalid_argument(*error);
  profile_ = profile;
}

void ServoMotion::setDrive(const ServoDrive& drive) {
  if (auto error = validate(drive)) throw std::invalid_argument(*error);
  drive_ = drive;
}

void ServoMotion::setGoal(double goal) {
  if (std::isfinite(goal)) goal_ = goal;
}

void ServoMotion::hold() {
  velocity_ = 0.0;
  profilePosition_ = horn_;
  goal_ = horn_;
}

void ServoMotion::reset(double position) {
  if (!std::isfinite(position)) return;
  profilePosition_ = position;
  goal_ = position;
  horn_ = position;
  output_ = position;
  velocity_ = 0.0;
}

void ServoMotion::step(double dtS) {
  if (!(dtS > 0.0) || !std::isfinite(dtS)) return;
  stepProfile(dtS);
  followProfile(dtS);
}

void ServoMotion::followProfile(double dtS) {
  if (drive_.lagS > 0.0) {
    // Exact for a profile held over the step: x += (p - x) (1 - exp(-dt / tau)).
    horn_ += (profilePosition_ - horn_) * -std::expm1(-dtS / drive_.lagS);
  } else {
    horn_ = profilePosition_;
  }
  if (drive_.backlash > 0.0) {
    const double half = 0.5 * drive_.backlash;
    output_ = std::clamp(output_, horn_ - half, horn_ + half);
  } else {
    output_ = horn_;
  }
}

void ServoMotion::stepProfile(double dtS) {
  const double vMax = limitOrInfinity(profile_.maxVelocity);
  const double aMax = limitOrInfinity(profile_.maxAcceleration);

  if (std::isinf(aMax)) {
    // Velocity-limited only (or not at all): a rectangular profile.
    const double distance = goal_ - profilePosition_;
    const double reach = vMax * dtS;
    if (std::abs(distance) <= reach) {
      profilePosition_ = goal_;
      velocity_ = 0.0;
    } else {
      velocity_ = std::copysign(vMax, distance);
      profilePosition_ += velocity_ * dtS;
    }
    return;
  }

  const int substeps = static_cast<int>(std::ceil(dtS / kMaxSubstepS));
  const double h = dtS / substeps;
  for (int i = 0; i < substeps; ++i) {
    const double distance = goal_ - profilePosition_;
    const double dir = distance >= 0.0 ? 1.0 : -1.0;
    const double d = std::abs(distance);
    const double v = dir * velocity_;  // speed towards the goal (negative: moving away)
    // The largest speed after this substep from which braking at aMax still stops on the goal:
    // d - (v + vNew) h / 2 >= vNew^2 / (2 aMax). (The discrete brake, velocity falling by aMax h
    // per substep with trapezoidal position updates, stops in exactly vNew^2 / (2 aMax).)
    const double slack = d - 0.5 * v * h;
    const double vBrake =
        slack > 0.0 ? aMax * (std::sqrt(0.25 * h * h + 2.0 * slack / aMax) - 0.5 * h) : -vMax;
    const double vNew = std::clamp(std::min(vBrake, vMax), v - aMax * h, v + aMax * h);
    const double move = 0.5 * (v + vNew) * h;
    if (d == 0.0 && std::abs(vNew) <= aMax * h && std::abs(v) <= aMax * h) {
      velocity_ = 0.0;  // resting on the goal
    } else if (d > 0.0 && (move >= d || (d <= aMax * h * h && std::abs(vNew) <= 2.0 * aMax * h))) {
      // Reaches the goal within this substep (or is within rounding of it), at a speed of about
      // aMax h: stop on it.
      profilePosition_ = goal_;
      velocity_ = 0.0;
    } else {
      profilePosition_ += dir * move;
      velocity_ = dir * vNew;
    }
  }
}

}  // namespace ballcloth::device
