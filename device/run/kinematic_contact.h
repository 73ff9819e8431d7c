// The kinematic estimate of the contact point, Xck (docs/model.md section 5.7): the static
// equilibrium's contact point Xc0(z) of the planner's geometry at the sample's measured fingertip
// heights (model::EquilibriumSolver, warm-started from the last equilibrium it found). It needs no
// IMU, so the ball's slip on the cloth does not touch it and it does not drift; it is as good as
// the model (the geometry, the quasi-static cloth) and the servos' reading of their own position
// (resolution, the backlash between horn and fingertip, the age of the read).
//
// Without an equilibrium at the measured heights (no taut cloth holds the ball there) the estimate
// holds its last value and the sample is not measured (add() returns false, measured() says so):
// the fused estimate then runs on the gyro alone and the slip indicator takes no step. Before the
// first equilibrium it is the start point the caller gives.
//
// Deterministic: the same heights in the same order give the same contact points to the bit, so a
// replay and a summary recomputed from a recording agree with the live run.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "model/equilibrium.h"
#include "model/equilibrium_solver.h"
#include "model/params.h"

namespace ballcloth::device {

class KinematicContact {
 public:
  // Throws std::invalid_argument for invalid params.
  explicit KinematicContact(const model::Params& p);

  // Starts the estimate at Xc0Mm (used until the first equilibrium) and takes the first heights.
  bool start(const Eigen::Vector2d& zMm, const Eigen::Vector2d& Xc0Mm);
  // The equilibrium at the measured heights; returns whether one was found (measured()).
  bool add(const Eigen::Vector2d& zMm);
  // Forget everything, the warm start included.
  void reset();

  const Eigen::Vector2d& contact() const { return Xck_; }  // Xck, mm
  bool measured() const { return measured_; }              // the last heights had an equilibrium
  long misses() const { return misses_; }  // heights without an equilibrium since the last reset

 private:
  model::EquilibriumSolver solver_;
  std::optional<model::Equilibrium> last_;
  Eigen::Vector2d Xck_{0, 0};
  bool measured_ = false;
  long misses_ = 0;
};

}  // namespace ballcloth::device
