// PhysicsBall: the ball on the cloth as MuJoCo simulates it (the physics bench). It owns the
// mjModel and mjData generated from the model's geometry and the PhysicsSettings
// (physics_model_xml.h) and speaks the model's frames and units: mm, s, rad; the base frame Σ of
// docs/model.md (anchor-triangle centroid at the origin, z up) and the flat-cloth frame Σ_cloth
// for the contact point.
//
// A physics bench is a model, not data: an independent plant that nobody tuned to the paper's
// bench or to the quasi-static model, so its disagreements with both are results.
//
// The contact point Xc is the cloth point under the ball's lowest point x_low = xG - R e_z: the
// lattice triangle whose deformed image, projected on the horizontal plane, holds (xG, yG) (where
// the cloth folds over itself and several do, the one whose point there is nearest x_low in
// height), and Xc the same barycentric combination of that triangle's flat-cloth corners. The
// ball touches the nodes, so x_low sits up to h^2 / (6 R) below the triangle's plane between
// them (depthMm).
//
// Slip: the horizontal velocity of the ball's material point at x_low, v_G + omega x (-R e_z),
// less the cloth's velocity there (the same barycentric combination of the node velocities).
//
// Not thread-safe: one thread creates, steps and reads it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "device/simulation/cloth_lattice.h"
#include "device/simulation/physics_model_xml.h"
#include "device/simulation/physics_settings.h"
#include "model/equilibrium_reason.h"
#include "model/params.h"

// MuJoCo's types, declared here so that users of this header need no MuJoCo include path.
struct mjModel_;
struct mjData_;

namespace ballcloth::device {

enum class PhysicsFailureKind {
  kInvalidParams,       // model::validate(params) failed
  kInvalidSettings,     // checkPhysicsSettings() found a setting out of range
  kNoStartEquilibrium,  // the quasi-static model has no equilibrium to start from at zStart
  kModelRefused,        // MuJoCo did not compile the generated model
  kMujocoError,         // MuJoCo raised an error while stepping (e.g. its stack ran out)
  kNotFinite,           // NaN or Inf in the state, or MuJoCo's bad-qpos/qvel/qacc warning
  kConstraintOverflow,  // MuJoCo ran out of contact or constraint rows
  kOverStretched,       // a member stretched beyond kBlowUpStretchPct
  kBallThroughCloth,    // the ball's lowest point is far below the cloth under it
  kBallOffCloth,        // no cloth under the ball
  kNotSettled,          // settling did not come to rest in its time
  kInvalidStep,         // step() was given a non-finite or non-positive dt or non-finite heights
};

// Why the plant cannot go on, as data and as English (the CLI's and the logs' words). setting is
// the one most likely responsible (a front end can point at its field), when there is one.
struct PhysicsFailure {
  PhysicsFailureKind kind = PhysicsFailureKind::kInvalidSettings;
  std::optional<PhysicsSetting> setting;
  std::optional<PhysicsSettingsProblem> settingsProblem;  // kInvalidSettings
  std::optional<model::NoEquilibriumReason> why;          // kNoStartEquilibrium
  double timeS = 0.0;                                     // simulated time of the failure
  std::string message;
};

// A member stretched beyond this is no longer an inextensible cloth: the step has blown up.
inline constexpr double kBlowUpStretchPct = 10.0;
// The ball's lowest point this far below the cloth under it has gone through the cloth, mm.
inline constexpr double kThroughClothMm = 10.0;

// When settle() calls the ball at rest: its speed and its angular speed below these for restS on
// end, within maxS of simulated time. The cloth's slack edges may swing on for a second after
// that; they do not touch the ball, which stays where it is to a micrometre.
struct SettleCriterion {
  double ballSpeedMmPerS = 0.05;
  double ballOmegaRadPerS = 0.002;
  double restS = 0.05;
  double maxS = 4.0;
};

struct PhysicsContact {
  bool found = false;
  Eigen::Vector2d Xc{0, 0};          // flat-cloth frame, mm
  Eigen::Vector3d clothMm{0, 0, 0};  // the cloth point under x_low, base frame
  double depthMm = 0.0;              // how far x_low is below that point (> 0: below)
  int triangle = -1;
  Eigen::Vector3d weights{0, 0, 0};
};

struct PhysicsBallCreation;

class PhysicsBall {
 public:
  // The plant at fingertip heights zStartMm (z1, z2; z3 = params.z3), with the ball settled on
  // the cloth: the cloth starts draped as the quasi-static model's equilibrium there
  // (cloth_drape.h) and settle() brings it to rest by `settle`; timeS() then restarts at 0 with
  // the ball at rest and its orientation the identity. Fails with the reason, naming the setting
  // where one is to blame.
  static PhysicsBallCreation create(const model::Params& params, const PhysicsSettings& settings,
                                    const Eigen::Vector2d& zStartMm = Eigen::Vector2d::Zero(),
                                    const SettleCriterion& settle = {});
  ~PhysicsBall();
  PhysicsBall(const PhysicsBall&) = delete;
  PhysicsBall& operator=(const PhysicsBall&) = delete;

  // Moves fingertips 1 and 2 to fingertipsMm over dtS (> 0), linearly across the substeps, and
  // advances by the whole substeps that bring timeS() nearest to the sum of the dtS given so far.
  // Returns false on a failure, and failure() says what: a refused input (kInvalidStep) changes
  // nothing; anything else breaks the plant (broken()), whose state then stays the last good one
  // (never NaN) and whose further steps fail the same way.
  bool step(double dtS, const Eigen::Vector2d& fingertipsMm);

  // Brings the ball to its static equilibrium at the fingertips' present heights: with the ball's
  // settle damping on and the contacts' friction off, the fingertips held, until the criterion
  // holds. Returns the simulated seconds it took, or nothing on a failure or when it did not come
  // to rest within criterion.maxS (failure() says which: kNotSettled leaves the plant usable).
  // Time goes on (timeS() advances); friction and damping are as before afterwards.
  //
  // Why without friction: MuJoCo's friction is a soft constraint, so under the steady tangential
  // load of a resting ball the contacts creep (a few tenths of a mm/s at mu = 0.24) and the ball
  // drifts on, for tens of seconds, towards the equilibrium it would have without friction: the
  // potential minimum, which is also what the quasi-static model computes. Settling without
  // friction reaches that minimum in about a second, the same from any path.
  std::optional<double> settle(const SettleCriterion& criterion = {});

  // State, in the model's frames and units.
  double timeS() const;
  const Eigen::Vector2d& fingertipsMm() const { return fingertipsMm_; }
  Eigen::Vector3d centreMm() const;        // xG, base frame
  Eigen::Quaterniond orientation() const;  // body -> base
  Eigen::Vector3d omegaBase() const;       // rad/s, base frame
  Eigen::Vector3d omegaBody() const;       // rad/s, the ball's own frame (what a gyro reads)
  Eigen::Vector3d velocityMmPerS() const;  // dxG/dt, base frame
  // The ball centre's mean acceleration over the last step, base frame, mm/s^2 (0 before any
  // step), and what an accelerometer at the centre reads: Q^-1 (a - g) in the body frame, in g.
  const Eigen::Vector3d& accelerationMmPerS2() const { return accelerationMmPerS2_; }
  Eigen::Vector3d specificForceBodyG() const;
  PhysicsContact contact() const;
  Eigen::Vector2d contactMm() const { return contact().Xc; }
  // Horizontal slip velocity at the contact (see the header comment), mm/s; zero without contact.
  Eigen::Vector2d slipMmPerS() const;
  // Current node positions (base frame, mm; corners at the fingertips), in lattice order; the
  // lattice gives the triangles.
  std::vector<Eigen::Vector3d> nodePositionsMm() const;
  // The largest (length / flat length - 1) over the members, %; 0 when all are slack.
  double maxStretchPct() const;
  // Simulated seconds the start took to settle.
  double startSettleS() const { return startSettleS_; }

  const ClothLattice& lattice() const { return lattice_; }
  const model::Params& params() const { return params_; }
  const PhysicsSettings& settings() const { return settings_; }
  // Why the last step() or settle() returned false; nothing before any failure.
  const std::optional<PhysicsFailure>& failure() const { return failure_; }
  bool broken() const { return broken_; }
  // MuJoCo's own figures of the last substep, for benchmarks: active constraint rows, contacts,
  // solver iterations.
  int constraintRows() const;
  int contacts() const;
  int solverIterationsUsed() const;

 private:
  struct MjDeleter {
    void operator()(mjModel_* m) const;
    void operator()(mjData_* d) const;
  };

  PhysicsBall(const model::Params& params, const PhysicsSettings& settings, ClothLattice lattice);
  std::optional<PhysicsFailure> load(const PhysicsModelStart& start);

  // One substep with the fingertips at z; false (and failure_ set) on a failure.
  bool substep(const Eigen::Vector2d& z);
  std::optional<PhysicsFailure> checkState() const;
  std::optional<PhysicsFailure> checkPlacement() const;
  void fail(PhysicsFailure f);
  void setSettleDamping(double perS);
  void setSettling(bool on);
  Eigen::Vector3d nodeMm(int node) const;
  Eigen::Vector3d nodeVelocityMmPerS(int node) const;
  void saveGood();
  void restoreGood();

  model::Params params_;
  PhysicsSettings settings_;
  ClothLattice lattice_;
  std::unique_ptr<mjModel_, MjDeleter> m_;
  std::unique_ptr<mjData_, MjDeleter> d_;
  int ballBody_ = -1;
  int ballQpos_ = 0;
  int ballDof_ = 0;
  std::vector<int> nodeBody_;  // per lattice node; -1 for the corners
  std::vector<int> nodeDof_;   // first of its three slide dofs; -1 for the corners
  std::vector<int> nodeQpos_;  // the same in qpos
  std::array<int, 3> fingertipMocap_{};
  Eigen::Vector2d fingertipsMm_{0, 0};
  double targetTimeS_ = 0.0;
  double startSettleS_ = 0.0;
  Eigen::Vector3d accelerationMmPerS2_{0, 0, 0};
  // The state after the last good step, restored on a failure.
  std::vector<double> goodQpos_, goodQvel_, goodWarmstart_, goodMocap_;
  double goodTime_ = 0.0;
  Eigen::Vector2d goodFingertipsMm_{0, 0};
  std::optional<PhysicsFailure> failure_;
  bool broken_ = false;
};

struct PhysicsBallCreation {
  std::unique_ptr<PhysicsBall> ball;  // null on a failure
  PhysicsFailure failure;             // meaningful when ball is null
  bool ok() const { return ball != nullptr; }
};

}  // namespace ballcloth::device
