// Statics of the physics bench: where the ball comes to rest on the MuJoCo cloth at given
// fingertip heights, and the linear map Xc0 = k B u of docs/model.md section 4 fitted to those
// resting points (the physics' own Table I) by the model's Levenberg-Marquardt
// (model::fitLinearMapToPoints).
//
// With friction, where a ball comes to rest depends on how it got there; the paths:
//   kFromModel     (the fit's default) each input starts from the quasi-static model's
//                  equilibrium there (the cloth draped as the model says, cloth_drape.h) and
//                  settles;
//   kFromLevel     each input starts settled at level fingertips, then the fingertips move to
//                  the input at rampSpeedMmPerS and the ball settles;
//   kContinuation  one plant visits the grid row by row, back and forth, the fingertips moving
//                  from each input to the next at rampSpeedMmPerS, settling at each; it starts
//                  from the model's equilibrium at the first input.
// Settling runs without friction (PhysicsBall::settle() says why), so the paths end within a few
// hundredths of a millimetre of each other; continuation arrives with the cloth still moving and
// now and then does not come to rest in time. At rest means SettleCriterion (physics_ball.h);
// settleS is the simulated time from the fingertips' arrival (or the start) to rest.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "device/simulation/physics_ball.h"
#include "device/simulation/physics_settings.h"
#include "model/linear_map.h"
#include "model/params.h"

namespace ballcloth::device {

enum class SettlePath { kFromModel, kFromLevel, kContinuation };

struct PhysicsStaticsOptions {
  SettlePath path = SettlePath::kFromModel;
  double rampSpeedMmPerS = 20.0;
  SettleCriterion criterion;
};

// One settled input, with the model's keys (Xc, xG, ok) and the physics' own figures.
struct PhysicsStatics {
  bool ok = false;
  std::optional<PhysicsFailure> failure;  // why not, when !ok
  Eigen::Vector2d u{0, 0};
  Eigen::Vector2d Xc{0, 0};     // flat-cloth frame, mm
  Eigen::Vector3d xG{0, 0, 0};  // base frame, mm
  double stretchPct = 0.0;      // largest member stretch at rest
  double settleS = 0.0;         // simulated seconds to rest
  double cpuS = 0.0;            // CPU seconds this input took (settling, ramps, the start)
};

// Settles the ball at fingertip heights z (z1, z2) by the path kFromModel or kFromLevel
// (kContinuation means a grid; a single input takes it as kFromModel).
PhysicsStatics settlePhysics(const model::Params& p, const PhysicsSettings& s,
                             const Eigen::Vector2d& z, const PhysicsStaticsOptions& options = {});

struct PhysicsFitOptions {
  model::Grid grid;  // the model's grid, z1, z2 in {-20, -16, ..., 20}; step 10 gives 25 inputs
  PhysicsStaticsOptions statics;
};

struct PhysicsFit {
  model::LinearFit fit;  // status kCancelled when the callback stopped it; seconds: wall time
  std::vector<PhysicsStatics> points;  // the grid: points[i * n + j] is at u = (v[i], v[j])
  double cpuS = 0.0;                   // CPU seconds of the whole fit, on the calling thread
};

// Settles every grid input by the options' path, then fits k and B to the settled points.
// progress (optional) is called after every input (stage kSolvingGrid, solved = inputs done) and
// through the fit (kFittingMap); returning false cancels.
PhysicsFit fitPhysicsLinearMap(const model::Params& p, const PhysicsSettings& s,
                               const PhysicsFitOptions& options = {},
                               const model::FitProgressCallback& progress = {});

}  // namespace ballcloth::device
