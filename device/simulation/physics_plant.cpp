#include "device/simulation/physics_plant.h"

#include <utility>

#include "device/simulation/quasi_static_ball.h"

namespace ballcloth::device {

namespace {

std::unique_ptr<PhysicsBall> created(const model::Params& p, const PhysicsSettings& s,
                                     const Eigen::Vector2d& zStartMm) {
  PhysicsBallCreation c = PhysicsBall::create(p, s, zStartMm);
  if (c.ok()) return std::move(c.ball);
  if (c.failure.kind == PhysicsFailureKind::kNoStartEquilibrium && c.failure.why) {
    throw NoStartEquilibrium(c.failure.message, *c.failure.why);
  }
  throw PhysicsStartFailure(std::move(c.failure));
}

}  // namespace

PhysicsPlant::PhysicsPlant(const model::Params& p, const PhysicsSettings& s,
                           const Eigen::Vector2d& zStartMm)
    : ball_(created(p, s, zStartMm)) {}

bool PhysicsPlant::step(double dtS, const Eigen::Vector2d& fingertipsMm) {
  if (ball_->step(dtS, fingertipsMm)) {
    lastError_.clear();
    return true;
  }
  lastError_ = ball_->failure() ? ball_->failure()->message : "physics: the step failed";
  return false;
}

PlantTruth PhysicsPlant::truth() const {
  PlantTruth t;
  t.XcMm = ball_->contactMm();
  t.xGMm = ball_->centreMm();
  t.Q = ball_->orientation();
  auto cloth = std::make_shared<ClothMesh>();
  const ClothLattice& lattice = ball_->lattice();
  for (const Eigen::Vector3d& node : ball_->nodePositionsMm()) {
    cloth->nodesMm.push_back(node.cast<float>());
  }
  cloth->triangles = lattice.triangles();
  cloth->corners = lattice.corners();
  t.cloth = std::move(cloth);
  return t;
}

Eigen::Vector3d PhysicsPlant::specificForceBaseG() const {
  return ball_->orientation() * ball_->specificForceBodyG();
}

std::unique_ptr<BallPlant> makePhysicsPlant(const model::Params& p, const PhysicsSettings& s,
                                            const Eigen::Vector2d& zStartMm) {
  return std::make_unique<PhysicsPlant>(p, s, zStartMm);
}

}  // namespace ballcloth::device
