#include "widgets/common/model_text.h"

#include <QLocale>
#include <charconv>
#include <cmath>
#include <string>

#include "model/number_text.h"

namespace ballcloth::widgets {
namespace {

QString point(const Eigen::Vector2d& v) {
  return ModelText::tr("(%1, %2) mm").arg(ModelText::number(v.x()), ModelText::number(v.y()));
}

QString leaf(const model::NoEquilibriumReason& r) {
  using model::NoEquilibriumCode;
  switch (r.code) {
    case NoEquilibriumCode::kNone:
      return {};
    case NoEquilibriumCode::kInvalidParams:
      // The panels validate the geometry before they solve; the detail stays with the CLI.
      return ModelText::tr("the geometry (a, A, R) is not usable");
    case NoEquilibriumCode::kInputNotFinite:
      return ModelText::tr("the input u = %1 is not finite").arg(point(r.uMm));
    case NoEquilibriumCode::kAnchorsOutOfReach:
      return ModelText::tr(
                 "anchors %1 and %2 are %3 mm apart, more than the 2A = %4 mm of cloth between "
                 "them: the cloth cannot reach")
          .arg(r.anchor)
          .arg(r.otherAnchor)
          .arg(ModelText::number(r.valueMm), ModelText::number(r.limitMm));
    case NoEquilibriumCode::kInfeasibleStart:
      return ModelText::tr("%1 (at the start, Xc = %2)")
          .arg(ModelText::reducedFailure(r.geometry), point(r.XcMm));
    case NoEquilibriumCode::kNoLowerPoint:
      return r.geometry == model::ReducedFailure::kNone
                 ? ModelText::tr("no lower feasible point near Xc = %1").arg(point(r.XcMm))
                 : ModelText::tr("no lower feasible point near Xc = %1: %2")
                       .arg(point(r.XcMm), ModelText::reducedFailure(r.geometry));
    case NoEquilibriumCode::kNoConvergence:
      return ModelText::tr("no convergence in %1 Newton iterations (|dzG/dXc| = %2)")
          .arg(r.count)
          .arg(ModelText::number(r.value));
    case NoEquilibriumCode::kSlackStrand:
      return ModelText::tr("strand %1 would be slack (tension %2 N): no taut equilibrium")
          .arg(r.anchor)
          .arg(ModelText::number(r.value));
    case NoEquilibriumCode::kStrandLeavesBall:
      return ModelText::tr(
                 "strand %1 leaves the ball before its lowest point (gamma = %2 rad): anchor %1 "
                 "is too low for the ball to rest on the cloth")
          .arg(r.anchor)
          .arg(ModelText::number(r.value));
    case NoEquilibriumCode::kNotStrictMinimum:
      return ModelText::tr(
                 "the stationary point at Xc = %1 is not a strict minimum (curvatures %2, %3 1/mm)")
          .arg(point(r.XcMm), ModelText::number(r.value), ModelText::number(r.value2));
    case NoEquilibriumCode::kConstraintsUnmet:
      return ModelText::tr("the constraints hold only to %1 mm").arg(ModelText::number(r.valueMm));
  }
  return ModelText::tr("unknown reason");
}

}  // namespace

namespace {

// The model's ASCII number in the default QLocale, with the same digits: the model decides how many
// (one rule for the CLI and the GUI), QLocale how they are written.
QString localized(const std::string& text) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || !std::isfinite(v)) return QString::fromStdString(text);
  QLocale locale;
  locale.setNumberOptions(locale.numberOptions() | QLocale::OmitGroupSeparator);
  const std::size_t e = text.find('e');
  const std::size_t dot = text.find('.');
  const std::size_t mantissaEnd = e == std::string::npos ? text.size() : e;
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(mantissaEnd - dot - 1);
  return locale.toString(v, e == std::string::npos ? 'f' : 'e', decimals);
}

}  // namespace

QString ModelText::number(double v) { return localized(model::numberText(v)); }

QString ModelText::mm(double v) { return localized(model::mmText(v)); }

QString ModelText::noEquilibrium(const model::NoEquilibriumReason& why) {
  switch (why.context) {
    case model::NoEquilibriumContext::kDirect:
      return leaf(why);
    case model::NoEquilibriumContext::kLevelAnchors:
      return tr("no equilibrium even with level anchors: %1").arg(leaf(why));
    case model::NoEquilibriumContext::kContinuation:
      return tr("followed from u = %1, the equilibrium ends near u = %2: %3")
          .arg(point(why.uFromMm), point(why.uEndMm), leaf(why));
  }
  return leaf(why);
}

QString ModelText::reducedFailure(model::ReducedFailure f) {
  using model::ReducedFailure;
  switch (f) {
    case ReducedFailure::kNone:
      return tr("no failure");
    case ReducedFailure::kAnchorInsideBall:
      return tr("an anchor would lie inside the ball (d_i <= R)");
    case ReducedFailure::kAnchorAboveCentre:
      return tr(
          "an anchor lies straight above the ball's centre (h_i = 0), where the strand's plane is "
          "undefined");
    case ReducedFailure::kLengthsUnmet:
      return tr(
          "the cloth lengths cannot be met: no ball position makes all three strands as long as "
          "the cloth from the contact point to its corners");
    case ReducedFailure::kSingular:
      return tr(
          "the three strand tangents are coplanar, so the cloth cannot carry the ball's "
          "weight");
    case ReducedFailure::kNonFinite:
      return tr("a non-finite value appeared in the solve");
  }
  return tr("unknown failure");
}

QString ModelText::spinWarning(const model::SpinWarning& w) {
  const auto n = [](double v) { return number(v); };
  switch (w.code) {
    case model::SpinWarningCode::kExceedsTravel:
      return tr("P = %1 mm exceeds the travel limit of %2 mm at f = %3 Hz; for %4 °/s use f ≥ %5 "
                "Hz (higher f shrinks the circle but makes slip on the cloth more likely)")
          .arg(mm(w.PMm), mm(w.zLimitMm), n(w.fHz), n(w.omegaDegPerS), n(w.fMinHz));
    case model::SpinWarningCode::kBeyondLinearMap:
      return tr("C = %1 mm is beyond the ~%2 mm where the linear map holds; the real circle will "
                "differ from the plan (try Exact inverse)")
          .arg(mm(w.CMm), n(w.limitMm));
    case model::SpinWarningCode::kAmbiguousCycle:
      return tr("the ball turns %1° per cycle, 180° or more: the net rotation of one cycle cannot "
                "tell the spin's size or sign; raise f")
          .arg(n(w.dthetaDeg));
    case model::SpinWarningCode::kExceedsSpeed:
      return tr("the fingers must move at up to %1 mm/s at f = %2 Hz, faster than the hand's limit "
                "of %3 mm/s: the hand slows them, the circle shrinks and the spin falls short")
          .arg(n(w.speedMmPerS), n(w.fHz), n(w.maxSpeedMmPerS));
  }
  return tr("unknown warning");
}

QString ModelText::spinRequest(const model::SpinPlan& plan) {
  using P = model::SpinRequestProblem;
  const QString v = number(plan.problemValue);
  switch (plan.problem) {
    case P::kNone:
      return plan.ok ? QString() : QString::fromStdString(plan.error);
    case P::kBallRadius:
      return tr("the ball radius R must be positive, got %1 mm").arg(v);
    case P::kGain:
      return tr("the linear map's gain k must be positive, got %1").arg(v);
    case P::kOmegaNotFinite:
      return tr("the target spin must be a finite number of deg/s");
    case P::kOmegaNegative:
      return tr("the target spin must be 0 or more (the clockwise circle spins the ball "
                "counter-clockwise), got %1 deg/s")
          .arg(v);
    case P::kFrequency:
      return tr("the circle frequency f must be positive, got %1 Hz").arg(v);
    case P::kTravel:
      return tr("the travel limit must be positive, got %1 mm").arg(v);
    case P::kSpeed:
      return tr("the speed limit must be 0 (none) or more, got %1 mm/s").arg(v);
    case P::kMatrixB:
      return tr("the matrix B must be invertible, got det(B) = %1").arg(v);
  }
  return QString::fromStdString(plan.error);
}

QString ModelText::paramsField(model::ParamsField f) {
  switch (f) {
    case model::ParamsField::kA:
      return tr("the fingertip spacing a");
    case model::ParamsField::kClothA:
      return tr("the cloth side A");
    case model::ParamsField::kR:
      return tr("the ball radius R");
    case model::ParamsField::kMass:
      return tr("the ball mass M");
    case model::ParamsField::kGravity:
      return tr("gravity g");
    case model::ParamsField::kZ3:
      return tr("the fixed fingertip height z3");
  }
  return tr("a parameter");
}

QString ModelText::params(const model::Params& p) {
  const auto problem = model::checkParams(p);
  if (!problem) return {};
  switch (problem->kind) {
    case model::ParamsProblemKind::kNotFinite:
      return tr("%1 must be a finite number, got %2")
          .arg(paramsField(problem->field), number(problem->value));
    case model::ParamsProblemKind::kNotPositive:
      return tr("%1 must be more than 0, got %2")
          .arg(paramsField(problem->field), number(problem->value));
    case model::ParamsProblemKind::kClothTooSmall:
      return tr("the cloth side A = %1 mm cannot hold the ball with the fingertip spacing a = %2 "
                "mm: "
                "the cloth must be larger than the fingertip triangle (A > a) to wrap the ball")
          .arg(mm(p.A), mm(p.a));
  }
  return QString::fromStdString(model::text(*problem, p));
}

QString ModelText::fitStatus(const model::LinearFit& fit) {
  switch (fit.status) {
    case model::FitStatus::kOk:
      return {};
    case model::FitStatus::kInvalidParams:
      return tr("the geometry (a, A, R) is not usable");
    case model::FitStatus::kInvalidGrid:
      return tr("the grid of inputs is not usable");
    case model::FitStatus::kTooFewSolved:
      return tr("only %1 of %2 grid inputs have an equilibrium: too few to fit k and B")
          .arg(fit.solved)
          .arg(fit.inputs);
    case model::FitStatus::kSolverFailed:
      return tr("Levenberg-Marquardt found no usable k and B");
    case model::FitStatus::kCancelled:
      return tr("Fit cancelled; the previous k and B stay in use.");
  }
  return tr("unknown fit status");
}

QString ModelText::linearFit(const model::LinearFit& fit) {
  const Eigen::Matrix2d& B = fit.map.B;
  return tr("k = %1\nB = [[%2, %3], [%4, %5]]\nRMSE %6 mm over %7 of %8 inputs (%9 s)")
      .arg(fit.map.k, 0, 'f', 4)
      .arg(B(0, 0), 0, 'f', 3)
      .arg(B(0, 1), 0, 'f', 3)
      .arg(B(1, 0), 0, 'f', 3)
      .arg(B(1, 1), 0, 'f', 3)
      .arg(fit.rmseMm, 0, 'f', 3)
      .arg(fit.solved)
      .arg(fit.inputs)
      .arg(fit.seconds, 0, 'f', 2);
}

QString ModelText::identificationRefusal(model::IdentificationRefusal code, double value) {
  using model::IdentificationRefusal;
  const auto n = [](double v) { return number(v); };
  switch (code) {
    case IdentificationRefusal::kTooFewSamples:
      return tr("the session has %1 IMU samples, too few to identify anything (needs %2)")
          .arg(n(value), n(model::kMinIdentificationSamples));
    case IdentificationRefusal::kTooShort:
      return tr("the session lasts %1 s, too short to identify anything (needs %2 s)")
          .arg(n(value), n(model::kMinIdentificationS));
    case IdentificationRefusal::kZ1Still:
      return tr("z1 barely moved (standard deviation %1 mm, needs %2 mm): cannot identify B's "
                "first column")
          .arg(n(value), n(model::kMinExcitationMm));
    case IdentificationRefusal::kZ2Still:
      return tr("z2 barely moved (standard deviation %1 mm, needs %2 mm): cannot identify B's "
                "second column")
          .arg(n(value), n(model::kMinExcitationMm));
    case IdentificationRefusal::kFingersTogether:
      return tr("z1 and z2 moved together (correlation %1): cannot tell B's two columns apart")
          .arg(n(value));
    case IdentificationRefusal::kNoSpin:
      return tr("the rolling built up too little spin about the vertical (spread %1°, needs %2°): "
                "cannot identify the spin efficiency")
          .arg(n(value), n(model::kMinSpinSpreadDeg));
    case IdentificationRefusal::kCommandStill:
      return tr("the commanded heights barely moved (standard deviation %1 mm): cannot identify "
                "the servo lag")
          .arg(n(value));
    case IdentificationRefusal::kBadSamples:
      return tr("sample %1 is not finite or not later than the one before: cannot identify from "
                "it")
          .arg(n(value));
  }
  return tr("cannot identify");
}

QString ModelText::exactInverse(const model::ExactInverse& inverse) {
  using model::ExactInverseStatus;
  switch (inverse.status) {
    case ExactInverseStatus::kOk:
      return {};
    case ExactInverseStatus::kNotFinite:
      return tr("the target is not finite");
    case ExactInverseStatus::kBadStart:
      return tr("no usable start (linear map or equilibrium)");
    case ExactInverseStatus::kNoEquilibrium:
      return tr("no equilibrium near the linear inverse: %1")
          .arg(noEquilibrium(inverse.equilibrium.why));
    case ExactInverseStatus::kSingular:
      return tr("the equilibrium map is singular at u = %1").arg(point(inverse.u));
    case ExactInverseStatus::kOutOfReach:
      return tr("out of reach: the closest equilibrium found is %1 mm off")
          .arg(number(inverse.missMm));
    case ExactInverseStatus::kNoConvergence:
      return tr("Newton's method did not converge (%1 mm off)").arg(number(inverse.missMm));
  }
  return tr("unknown failure");
}

QString ModelText::exactPlan(const model::ExactPlan& plan) {
  using model::ExactPlanStatus;
  switch (plan.status) {
    case ExactPlanStatus::kOk:
      return {};
    case ExactPlanStatus::kInvalidInput:
      return tr("the plan's inputs are not usable");
    case ExactPlanStatus::kNotPeriodic:
      return tr("the orbit never repeats, so no period can be sampled");
    case ExactPlanStatus::kInverseFailed:
      return tr("no exact inverse at t = %1 s, Xcr = %2: %3")
          .arg(number(plan.failedTS), point(plan.failedXcMm), exactInverse(plan.inverse));
    case ExactPlanStatus::kInterpolationOff:
      return tr("between its %1 points the input misses the orbit by up to %2 mm: use more points")
          .arg(plan.report.points)
          .arg(number(plan.report.maxContactErrorMm));
  }
  return tr("unknown failure");
}

}  // namespace ballcloth::widgets
