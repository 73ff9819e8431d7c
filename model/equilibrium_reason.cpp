#include "model/equilibrium_reason.h"

#include "model/number_text.h"

namespace ballcloth::model {
namespace {

std::string point(const Eigen::Vector2d& v) {
  return "(" + numberText(v.x()) + ", " + numberText(v.y()) + ") mm";
}

std::string leaf(const NoEquilibriumReason& r) {
  switch (r.code) {
    case NoEquilibriumCode::kNone:
      return {};
    case NoEquilibriumCode::kInvalidParams:
      return r.paramsError;
    case NoEquilibriumCode::kInputNotFinite:
      return "the input u = " + point(r.uMm) + " is not finite";
    case NoEquilibriumCode::kAnchorsOutOfReach:
      return "anchors " + std::to_string(r.anchor) + " and " + std::to_string(r.otherAnchor) +
             " are " + numberText(r.valueMm) + " mm apart, more than the 2A = " +
             numberText(r.limitMm) + " mm of cloth between them: the cloth cannot reach";
    case NoEquilibriumCode::kInfeasibleStart:
      return std::string(describe(r.geometry)) + " (at the start, Xc = " + point(r.XcMm) + ")";
    case NoEquilibriumCode::kNoLowerPoint:
      return "no lower feasible point near Xc = " + point(r.XcMm) +
             (r.geometry != ReducedFailure::kNone ? std::string(": ") + describe(r.geometry)
                                                  : std::string());
    case NoEquilibriumCode::kNoConvergence:
      return "no convergence in " + std::to_string(r.count) +
             " Newton iterations (|dzG/dXc| = " + numberText(r.value) + ")";
    case NoEquilibriumCode::kSlackStrand:
      return "strand " + std::to_string(r.anchor) + " would be slack (tension " +
             numberText(r.value) + " N): no taut equilibrium";
    case NoEquilibriumCode::kStrandLeavesBall:
      return "strand " + std::to_string(r.anchor) + " leaves the ball before its lowest point " +
             "(gamma = " + numberText(r.value) + " rad): anchor " + std::to_string(r.anchor) +
             " is too low for the ball to rest on the cloth";
    case NoEquilibriumCode::kNotStrictMinimum:
      return "the stationary point at Xc = " + point(r.XcMm) +
             " is not a strict minimum (curvatures " + numberText(r.value) + ", " +
             numberText(r.value2) + " 1/mm)";
    case NoEquilibriumCode::kConstraintsUnmet:
      return "the constraints hold only to " + numberText(r.valueMm) + " mm";
  }
  return "unknown reason";
}

}  // namespace

std::string describe(const NoEquilibriumReason& r) {
  switch (r.context) {
    case NoEquilibriumContext::kDirect:
      return leaf(r);
    case NoEquilibriumContext::kLevelAnchors:
      return "no equilibrium even with level anchors: " + leaf(r);
    case NoEquilibriumContext::kContinuation:
      return "followed from u = " + point(r.uFromMm) + ", the equilibrium ends near u = " +
             point(r.uEndMm) + ": " + leaf(r);
  }
  return leaf(r);
}

}  // namespace ballcloth::model
