#include "device/sim/servo_motion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ballcloth::device {

namespace {
constexpr double kRevPerMinPerProfileVelocity = 0.229;    // Profile Velocity unit, rev/min
constexpr double kRevPerMin2PerProfileAccel = 214.577;    // Profile Acceleration unit, rev/min^2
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

ServoMotion::ServoMotion(const ServoProfile& profile, double position)
    : position_(position), goal_(position) {
  setProfile(profile);
  if (!std::isfinite(position)) throw std::invalid_argument("servo: start position must be finite");
}

void ServoMotion::setProfile(const ServoProfile& profile) {
  if (auto error = validate(profile)) throw std::invalid_argument(*error);
  profile_ = profile;
}

void ServoMotion::setGoal(double goal) {
  if (std::isfinite(goal)) goal_ = goal;
}

void ServoMotion::hold() {
  velocity_ = 0.0;
  goal_ = position_;
}

void ServoMotion::reset(double position) {
  if (!std::isfinite(position)) return;
  position_ = position;
  goal_ = position;
  velocity_ = 0.0;
}

void ServoMotion::step(double dtS) {
  if (!(dtS > 0.0) || !std::isfinite(dtS)) return;
  const double vMax = limitOrInfinity(profile_.maxVelocity);
  const double aMax = limitOrInfinity(profile_.maxAcceleration);

  if (std::isinf(aMax)) {
    // Velocity-limited only (or not at all): a rectangular profile.
    const double distance = goal_ - position_;
    const double reach = vMax * dtS;
    if (std::abs(distance) <= reach) {
      position_ = goal_;
      velocity_ = 0.0;
    } else {
      velocity_ = std::copysign(vMax, distance);
      position_ += velocity_ * dtS;
    }
    return;
  }

  const int substeps = static_cast<int>(std::ceil(dtS / kMaxSubstepS));
  const double h = dtS / substeps;
  for (int i = 0; i < substeps; ++i) {
    const double distance = goal_ - position_;
    if (distance == 0.0 && std::abs(velocity_) <= aMax * h) {
      velocity_ = 0.0;
      continue;
    }
    // The fastest velocity from which a brake at aMax still stops on the goal, capped by vMax.
    const double vWanted = std::copysign(std::min(vMax, std::sqrt(2.0 * aMax * std::abs(distance))),
                                         distance);
    const double dv = std::clamp(vWanted - velocity_, -aMax * h, aMax * h);
    const double vNew = velocity_ + dv;
    const double move = 0.5 * (velocity_ + vNew) * h;
    // Landing on (or crossing) the goal within this substep: stop there. The velocity there is at
    // most about aMax * h, so the jump to zero is one substep's worth of braking.
    if ((distance > 0.0 && move >= distance) || (distance < 0.0 && move <= distance)) {
      position_ = goal_;
      velocity_ = 0.0;
    } else {
      position_ += move;
      velocity_ = vNew;
    }
  }
}

}  // namespace ballcloth::device
