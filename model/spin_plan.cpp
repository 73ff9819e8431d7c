#include "model/spin_plan.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>

#include "model/number_text.h"

namespace ballcloth::model {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
// docs/model.md section 4: the linear map is good for |Xc0| <= 10 mm. Section 6's worked example
// (10 deg/s at 0.5 Hz on R = 30 mm, C = 10.14 mm) is just past it, and says so: the bound is the
// model's, not something to move so that a default looks clean.
constexpr double kLinearMapRangeMm = 10.0;

struct RequestProblem {
  SpinRequestProblem problem = SpinRequestProblem::kNone;
  double value = 0.0;
  std::string text;
};

std::optional<RequestProblem> validateRequest(const SpinRequest& r) {
  using P = SpinRequestProblem;
  std::ostringstream m;
  RequestProblem p;
  if (!std::isfinite(r.R) || r.R <= 0.0) {
    p = {P::kBallRadius, r.R, {}};
    m << "ball radius R must be positive and finite, got " << r.R << " mm";
  } else if (!std::isfinite(r.k) || r.k <= 0.0) {
    p = {P::kGain, r.k, {}};
    m << "linear-map gain k must be positive and finite, got " << r.k;
  } else if (!std::isfinite(r.omegaDegPerS)) {
    p = {P::kOmegaNotFinite, r.omegaDegPerS, {}};
    m << "target spin omega must be finite, got " << r.omegaDegPerS << " deg/s";
  } else if (r.omegaDegPerS < 0.0) {
    p = {P::kOmegaNegative, r.omegaDegPerS, {}};
    m << "target spin omega must be >= 0 (the clockwise circle spins the ball counter-clockwise), "
      << "got " << r.omegaDegPerS << " deg/s";
  } else if (!std::isfinite(r.fHz) || r.fHz <= 0.0) {
    p = {P::kFrequency, r.fHz, {}};
    m << "circle frequency f must be positive and finite, got " << r.fHz << " Hz";
  } else if (!std::isfinite(r.zLimitMm) || r.zLimitMm <= 0.0) {
    p = {P::kTravel, r.zLimitMm, {}};
    m << "travel limit must be positive and finite, got " << r.zLimitMm << " mm";
  } else if (!std::isfinite(r.maxSpeedMmPerS) || r.maxSpeedMmPerS < 0.0) {
    p = {P::kSpeed, r.maxSpeedMmPerS, {}};
    m << "speed limit must be >= 0 and finite (0: none), got " << r.maxSpeedMmPerS << " mm/s";
  } else if (!r.B.allFinite() || std::abs(r.B.determinant()) < 1e-9) {
    p = {P::kMatrixB, r.B.determinant(), {}};
    m << "matrix B must be finite and invertible, got det(B) = " << r.B.determinant();
  } else {
    return std::nullopt;
  }
  p.text = m.str();
  return p;
}

double omegaRadPerS(const SpinRequest& r) { return r.omegaDegPerS * kPi / 180.0; }

double circleRadiusMm(const SpinRequest& r, double fHz) {
  const double w = omegaRadPerS(r) / (kTwoPi * fHz);
  return r.R * std::sqrt(w * w + 2.0 * w);
}

// max_i |row i of B^-1|: P_max = (C / k) times this.
double maxInverseRowNorm(const Eigen::Matrix2d& B) {
  const Eigen::Matrix2d M = B.inverse();
  return std::max(M.row(0).norm(), M.row(1).norm());
}

}  // namespace

Eigen::Matrix2d idealB() {
  const double s = std::sqrt(3.0) / 2.0;
  Eigen::Matrix2d B;
  B << s, -s, 0.5, 0.5;
  return B;
}

double spinAmplitudeMm(const SpinRequest& request, double fHz) {
  return circleRadiusMm(request, fHz) / request.k * maxInverseRowNorm(request.B);
}

SpinPlan planSpin(const SpinRequest& request) {
  SpinPlan plan;
  plan.request = request;
  if (auto problem = validateRequest(request)) {
    plan.error = problem->text;
    plan.problem = problem->problem;
    plan.problemValue = problem->value;
    return plan;
  }
  plan.ok = true;
  const double R = request.R;
  const double f = request.fHz;
  plan.w = omegaRadPerS(request) / (kTwoPi * f);
  plan.CMm = circleRadiusMm(request, f);
  const double C = plan.CMm;
  plan.RcMm = R * C / std::hypot(R, C);
  plan.dthetaRadPerCycle = kTwoPi * (std::hypot(C, R) / R - 1.0);
  plan.axisTiltRad = std::atan2(C, R);

  const Eigen::Matrix2d M = request.B.inverse();
  for (int i = 0; i < 2; ++i) {
    plan.amplitudeMm(i) = C / request.k * M.row(i).norm();
    double phase = std::atan2(M(i, 0), -M(i, 1));
    if (phase < 0.0) {
      phase += kTwoPi;
    }
    plan.phaseRad(i) = phase;
  }
  plan.PMm = plan.amplitudeMm.maxCoeff();
  plan.peakSpeedMmPerS = kTwoPi * f * plan.PMm;

  // Travel: P = (R / k) rowNorm sqrt(w^2 + 2w) <= zLimit  <=>  w <= sqrt(1 + c^2) - 1.
  const double c = request.k * request.zLimitMm / (R * maxInverseRowNorm(request.B));
  const double wMax = std::sqrt(1.0 + c * c) - 1.0;
  plan.fMinHz = omegaRadPerS(request) / (kTwoPi * wMax);
  plan.fits = plan.PMm <= request.zLimitMm;

  std::vector<double> fs{f, 0.25, 0.5, 1.0, 2.0};
  if (plan.fMinHz > 0.0) {
    fs.push_back(plan.fMinHz);
  }
  std::sort(fs.begin(), fs.end());
  fs.erase(
      std::unique(fs.begin(), fs.end(),
                  [](double x, double y) { return std::abs(x - y) <= 1e-12 * std::max(x, y); }),
      fs.end());
  for (double fi : fs) {
    const double P = spinAmplitudeMm(request, fi);
    // The point at fMin fits by construction; compare with a relative slack for rounding.
    plan.tradeoff.push_back({fi, P, P <= request.zLimitMm * (1.0 + 1e-12)});
  }

  SpinWarning w;
  w.PMm = plan.PMm;
  w.zLimitMm = request.zLimitMm;
  w.fHz = f;
  w.omegaDegPerS = request.omegaDegPerS;
  w.fMinHz = plan.fMinHz;
  w.CMm = C;
  w.limitMm = kLinearMapRangeMm;
  w.dthetaDeg = plan.dthetaRadPerCycle * 180.0 / kPi;
  w.speedMmPerS = plan.peakSpeedMmPerS;
  w.maxSpeedMmPerS = request.maxSpeedMmPerS;
  for (const auto& [applies, code] :
       {std::pair{!plan.fits, SpinWarningCode::kExceedsTravel},
        std::pair{C > kLinearMapRangeMm, SpinWarningCode::kBeyondLinearMap},
        std::pair{plan.dthetaRadPerCycle >= kPi, SpinWarningCode::kAmbiguousCycle},
        std::pair{request.maxSpeedMmPerS > 0.0 && plan.peakSpeedMmPerS > request.maxSpeedMmPerS,
                  SpinWarningCode::kExceedsSpeed}}) {
    if (!applies) continue;
    w.code = code;
    plan.warnings.push_back(w);
  }
  return plan;
}

std::string describe(const SpinWarning& w) {
  switch (w.code) {
    case SpinWarningCode::kExceedsTravel:
      return "P = " + mmText(w.PMm) + " mm exceeds the travel limit of " + mmText(w.zLimitMm) +
             " mm at f = " + numberText(w.fHz) + " Hz; for " + numberText(w.omegaDegPerS) +
             " deg/s use f >= " + numberText(w.fMinHz) +
             " Hz (higher f shrinks the circle but makes slip on the cloth more likely)";
    case SpinWarningCode::kBeyondLinearMap:
      return "C = " + mmText(w.CMm) + " mm is beyond the ~" + numberText(w.limitMm) +
             " mm where the linear map holds; the real circle will differ from the plan";
    case SpinWarningCode::kAmbiguousCycle:
      return "the ball turns " + numberText(w.dthetaDeg) +
             " deg per cycle, 180 deg or more: the net rotation of one cycle cannot tell the "
             "spin's size or sign; raise f";
    case SpinWarningCode::kExceedsSpeed:
      return "the fingers must move at up to " + numberText(w.speedMmPerS) + " mm/s at f = " +
             numberText(w.fHz) + " Hz, faster than the hand's limit of " +
             numberText(w.maxSpeedMmPerS) +
             " mm/s: the hand slows them, the circle shrinks and the spin falls short";
  }
  return "unknown warning";
}

Orbit SpinPlan::orbit() const {
  Orbit o;
  o.type = OrbitType::kCircle;
  o.amplitudeMm = CMm;
  o.fHz = request.fHz;
  return o;
}

Eigen::Vector2d SpinPlan::contactAt(double tS) const { return orbit().at(tS); }

Eigen::Vector2d SpinPlan::inputAt(double tS) const {
  const double th = kTwoPi * request.fHz * tS;
  return {amplitudeMm(0) * std::sin(th + phaseRad(0)), amplitudeMm(1) * std::sin(th + phaseRad(1))};
}

Eigen::Vector3d SpinPlan::axisAt(double tS) const {
  const Eigen::Vector2d Xc = contactAt(tS);
  return Eigen::Vector3d(Xc.x(), Xc.y(), request.R).normalized();
}

}  // namespace ballcloth::model
