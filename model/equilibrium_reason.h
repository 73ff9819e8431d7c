// Why a solve found no equilibrium, as data (a code and the numbers it speaks of) so that each
// front end words it in its own language: describe() gives the English text that
// Equilibrium::reason and the CLI carry, the GUI formats the same fields with tr()
// (widgets/common/model_text.h). The codes follow the checks of EquilibriumSolver (docs/model.md
// sections 2 and 3).
#pragma once

#include <Eigen/Core>
#include <string>

#include "model/reduced_equilibrium.h"

namespace ballcloth::model {

enum class NoEquilibriumCode {
  kNone,               // an equilibrium was found
  kInvalidParams,      // Params failed validate(); paramsError holds its (English) message
  kInputNotFinite,     // uMm is not finite
  kAnchorsOutOfReach,  // anchors `anchor` and `otherAnchor` are valueMm apart, >= limitMm = 2 A
  kInfeasibleStart,    // the descent's start XcMm is infeasible: `geometry` says how
  kNoLowerPoint,       // no lower feasible point near XcMm; `geometry` the last trial's failure
  kNoConvergence,      // no convergence in `count` Newton iterations; value = |dzG/dXc|
  kSlackStrand,        // strand `anchor` would be slack; value = its tension, N
  kStrandLeavesBall,   // strand `anchor` leaves the ball before the lowest point; value = gamma
  kNotStrictMinimum,   // the stationary point XcMm is no strict minimum; value, value2 = curvatures
  kConstraintsUnmet,   // the constraints hold only to valueMm
};

// Where the solver was when the code above happened.
enum class NoEquilibriumContext {
  kDirect,        // at the input itself
  kLevelAnchors,  // already at the symmetric input (z3, z3) the cold start begins from
  kContinuation,  // following the equilibrium from uFromMm, it ends near uEndMm
};

struct NoEquilibriumReason {
  NoEquilibriumCode code = NoEquilibriumCode::kNone;
  NoEquilibriumContext context = NoEquilibriumContext::kDirect;
  Eigen::Vector2d uMm{0, 0};      // kInputNotFinite
  Eigen::Vector2d uFromMm{0, 0};  // kContinuation
  Eigen::Vector2d uEndMm{0, 0};   // kContinuation
  Eigen::Vector2d XcMm{0, 0};
  ReducedFailure geometry = ReducedFailure::kNone;
  int anchor = 0;       // 1-based anchor / strand number
  int otherAnchor = 0;  // 1-based
  int count = 0;
  double value = 0.0;
  double value2 = 0.0;
  double valueMm = 0.0;
  double limitMm = 0.0;
  std::string paramsError;  // kInvalidParams only
};

// The English text, e.g. "strand 2 would be slack (tension -0.01 N): no taut equilibrium".
std::string describe(const NoEquilibriumReason& r);

// Every code and context, for tests and formatters that must cover them all.
inline constexpr NoEquilibriumCode kAllNoEquilibriumCodes[] = {
    NoEquilibriumCode::kNone,           NoEquilibriumCode::kInvalidParams,
    NoEquilibriumCode::kInputNotFinite, NoEquilibriumCode::kAnchorsOutOfReach,
    NoEquilibriumCode::kInfeasibleStart, NoEquilibriumCode::kNoLowerPoint,
    NoEquilibriumCode::kNoConvergence,  NoEquilibriumCode::kSlackStrand,
    NoEquilibriumCode::kStrandLeavesBall, NoEquilibriumCode::kNotStrictMinimum,
    NoEquilibriumCode::kConstraintsUnmet,
};
inline constexpr NoEquilibriumContext kAllNoEquilibriumContexts[] = {
    NoEquilibriumContext::kDirect, NoEquilibriumContext::kLevelAnchors,
    NoEquilibriumContext::kContinuation};
inline constexpr ReducedFailure kAllReducedFailures[] = {
    ReducedFailure::kNone,     ReducedFailure::kAnchorInsideBall, ReducedFailure::kAnchorAboveCentre,
    ReducedFailure::kLengthsUnmet, ReducedFailure::kSingular,     ReducedFailure::kNonFinite};

}  // namespace ballcloth::model
