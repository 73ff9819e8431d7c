#include "device/run/kinematic_contact.h"

#include <stdexcept>

namespace ballcloth::device {

namespace {

const model::Params& validated(const model::Params& p) {
  if (auto e = model::validate(p)) throw std::invalid_argument("kinematic contact: " + *e);
  return p;
}

}  // namespace

KinematicContact::KinematicContact(const model::Params& p) : solver_(validated(p)) {}

bool KinematicContact::start(const Eigen::Vector2d& zMm, const Eigen::Vector2d& Xc0Mm) {
  reset();
  Xck_ = Xc0Mm;
  return add(zMm);
}

bool KinematicContact::add(const Eigen::Vector2d& zMm) {
  measured_ = false;
  if (zMm.allFinite()) {
    model::Equilibrium eq = last_ ? solver_.solve(zMm, *last_) : solver_.solve(zMm);
    if (eq.ok()) {
      Xck_ = eq.Xc;
      last_ = std::move(eq);
      measured_ = true;
    }
  }
  if (!measured_) ++misses_;
  return measured_;
}

void KinematicContact::reset() {
  last_.reset();
  Xck_.setZero();
  measured_ = false;
  misses_ = 0;
}

}  // namespace ballcloth::device
