// PhysicsPlant: the physics bench as a BallPlant (ball_plant.h): MuJoCo's ball on the lattice
// cloth (PhysicsBall, physics_ball.h), stepped by the fingertip heights the simulated servos
// reach, so BallSimulator puts the same IMU in it as in the quasi-static ball.
//
// Its truth is the physics ball's own: the contact point under its lowest point, its centre and
// orientation, and the cloth as the lattice's deformed surface (ClothMesh: the node positions, the
// lattice's triangles and corners). The IMU reads its angular velocity and the specific force of
// its centre's acceleration. Spin and roll are lost, or not, by the contact's friction: there are
// no efficiencies to set.
//
// A physics failure (a blow-up, NaN, the ball through or off the cloth) breaks the plant: step()
// returns false, lastError() names it (and the setting most likely to blame), broken() stays true,
// and the state stays the last good one, so nothing non-finite reaches a recording. Whoever steps
// it stops the run on broken().
//
// A physics bench is a model, not data.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <stdexcept>
#include <string>

#include "device/simulation/ball_plant.h"
#include "device/simulation/physics_ball.h"
#include "device/simulation/physics_settings.h"
#include "model/params.h"

namespace ballcloth::device {

// Thrown when the physics plant cannot start (settings out of range, a model MuJoCo refuses, a
// start that does not settle); failure says why as data.
struct PhysicsStartFailure : std::invalid_argument {
  explicit PhysicsStartFailure(PhysicsFailure f)
      : std::invalid_argument(f.message), failure(std::move(f)) {}
  PhysicsFailure failure;
};

class PhysicsPlant : public BallPlant {
 public:
  // The physics ball on geometry p with settings s, settled at fingertip heights zStartMm. Throws
  // NoStartEquilibrium (quasi_static_ball.h) when the quasi-static model has no equilibrium to
  // start from there, and PhysicsStartFailure for any other failure to start.
  PhysicsPlant(const model::Params& p, const PhysicsSettings& s,
               const Eigen::Vector2d& zStartMm = Eigen::Vector2d::Zero());

  bool step(double dtS, const Eigen::Vector2d& fingertipsMm) override;
  double timeS() const override { return ball_->timeS(); }
  Eigen::Vector2d fingertipsMm() const override { return ball_->fingertipsMm(); }
  PlantTruth truth() const override;
  Eigen::Quaterniond orientation() const override { return ball_->orientation(); }
  Eigen::Vector3d omegaBase() const override { return ball_->omegaBase(); }
  Eigen::Vector3d specificForceBaseG() const override;
  const std::string& lastError() const override { return lastError_; }
  bool broken() const override { return ball_->broken(); }
  const model::Params& params() const override { return ball_->params(); }

  const PhysicsBall& ball() const { return *ball_; }

 private:
  std::unique_ptr<PhysicsBall> ball_;
  std::string lastError_;
};

// A PhysicsPlant as a BallPlant, throwing as its constructor does: what makeBenchPlant() calls, so
// that a program can stand in its own definition that loads the physics on demand (ballcloth-cli's
// app/cli/on_demand/physics_on_demand.cpp) and start without MuJoCo.
std::unique_ptr<BallPlant> makePhysicsPlant(const model::Params& p, const PhysicsSettings& s,
                                            const Eigen::Vector2d& zStartMm);

}  // namespace ballcloth::device
