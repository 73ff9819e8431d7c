// Circle-based planning of a spin about the vertical (docs/model.md section 6).
//
// Rolling the contact point clockwise round Xc(t) = (C cos 2 pi f t, -C sin 2 pi f t) turns the
// ball per revolution by
//     dtheta_r = 2 pi (sqrt(C^2 + R^2) / R - 1)
// about n_r(t) = (C cos 2 pi f t, -C sin 2 pi f t, R) / sqrt(C^2 + R^2), tilted atan(C / R) from
// the vertical. For a target spin omega (rad/s), w = omega / (2 pi f) and C = R sqrt(w^2 + 2 w),
// so that dtheta_r = 2 pi w = omega / f; the contact point draws a circle of radius
// Rc = R C / sqrt(R^2 + C^2) on the ball.
//
// Input, quasi-statically through the linear inverse of section 4: u(t) = (1/k) B^-1 Xc(t). Writing
// M = B^-1, u(t) = (C/k) (M_:0 cos th - M_:1 sin th), th = 2 pi f t, so finger i moves as
//     z_i(t) = P_i sin(th + phase_i),  P_i = (C/k) |M_i:|,  phase_i = atan2(M_i0, -M_i1).
// For the ideal B = [[sqrt3/2, -sqrt3/2], [1/2, 1/2]], M = [[1/sqrt3, 1], [-1/sqrt3, 1]], so
// P_1 = P_2 = P = 2 C / (sqrt3 k) with phases 5 pi/6 and 7 pi/6.
//
// Travel: P_i <= zLimit for both fingers. P falls as f rises (w = omega / (2 pi f)); with
// c = k zLimit / (R max_i |M_i:|) it fits exactly when w <= sqrt(1 + c^2) - 1, i.e. for
//     f >= fMin = omega / (2 pi (sqrt(1 + c^2) - 1)).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "model/orbit.h"

namespace ballcloth::model {

// The B of docs/model.md section 4 that every fit reproduces to two decimals.
Eigen::Matrix2d idealB();

struct SpinRequest {
  double R = 30.0;               // ball radius, mm
  double k = 0.0;                // fitted gain of the linear map (mm of Xc per mm of u)
  Eigen::Matrix2d B = idealB();  // a fitted B may be given instead
  double omegaDegPerS = 0.0;     // target spin about the vertical, counter-clockwise, >= 0
  double fHz = 0.5;              // revolutions of the contact point per second
  double zLimitMm = 20.0;        // anchor travel |z_i| <= zLimit
  // The hand's command speed limit (device SafetyConfig::maxSpeedMmPerS); a plan whose fingers
  // must move faster is slowed by the hand, its circle shrinks and the spin falls short. 0: no
  // check.
  double maxSpeedMmPerS = 100.0;
};

// One point of the (P, f) trade-off for the requested omega.
struct TradeoffPoint {
  double fHz = 0.0;
  double PMm = 0.0;  // largest finger amplitude at that f
  bool fits = false;
};

// A caveat about a plan, as data; describe() words it in English (the CLI), the GUI with tr().
enum class SpinWarningCode {
  kExceedsTravel,     // P = PMm > zLimitMm at fHz; for omegaDegPerS, f >= fMinHz fits
  kBeyondLinearMap,   // C = CMm beyond the ~limitMm where the linear map holds
  kAmbiguousCycle,    // the ball turns dthetaDeg >= 180 deg per cycle
  kExceedsSpeed,      // the fingers must move at speedMmPerS > maxSpeedMmPerS at fHz
};

inline constexpr SpinWarningCode kAllSpinWarningCodes[] = {
    SpinWarningCode::kExceedsTravel, SpinWarningCode::kBeyondLinearMap,
    SpinWarningCode::kAmbiguousCycle, SpinWarningCode::kExceedsSpeed};

struct SpinWarning {
  SpinWarningCode code = SpinWarningCode::kExceedsTravel;
  double PMm = 0.0;
  double zLimitMm = 0.0;
  double fHz = 0.0;
  double omegaDegPerS = 0.0;
  double fMinHz = 0.0;
  double CMm = 0.0;
  double limitMm = 0.0;
  double dthetaDeg = 0.0;
  double speedMmPerS = 0.0;
  double maxSpeedMmPerS = 0.0;
};

// E.g. "C = 11.9 mm is beyond the ~10 mm where the linear map holds; ...".
std::string describe(const SpinWarning& w);

// Which input of a SpinRequest is not usable, as data; the value is the one given.
enum class SpinRequestProblem {
  kNone,
  kBallRadius,      // R not positive and finite, mm
  kGain,            // k not positive and finite
  kOmegaNotFinite,  // deg/s
  kOmegaNegative,   // deg/s: the clockwise circle spins the ball counter-clockwise
  kFrequency,       // f not positive and finite, Hz
  kTravel,          // zLimit not positive and finite, mm
  kSpeed,           // maxSpeed negative or not finite, mm/s
  kMatrixB,         // B not finite or not invertible; value = det(B)
};

struct SpinPlan {
  bool ok = false;
  std::string error;  // says which input is wrong when !ok (English, for the CLI)
  SpinRequestProblem problem = SpinRequestProblem::kNone;  // the same as data
  double problemValue = 0.0;

  SpinRequest request;
  double w = 0.0;                  // omega / (2 pi f), revolutions of spin per contact revolution
  double CMm = 0.0;                // planned circle radius in the cloth
  double RcMm = 0.0;               // the circle the contact point draws on the ball
  double dthetaRadPerCycle = 0.0;  // dtheta_r
  double axisTiltRad = 0.0;        // atan(C / R)
  Eigen::Vector2d amplitudeMm{0.0, 0.0};  // P_1, P_2
  Eigen::Vector2d phaseRad{0.0, 0.0};     // phase_1, phase_2 in [0, 2 pi)
  double PMm = 0.0;                       // max(P_1, P_2); = P_1 = P_2 for the ideal B
  double peakSpeedMmPerS = 0.0;           // 2 pi f P, the fastest finger's peak speed

  // Travel check.
  bool fits = false;
  double fMinHz = 0.0;  // lowest f at which P fits for this omega (0 when omega = 0)
  std::vector<TradeoffPoint> tradeoff;  // P at the requested f, fMin and a few common f, by f
  // Why it does not fit, and caveats (C beyond the linear map's 10 mm, ...).
  std::vector<SpinWarning> warnings;

  // The reference circle as an Orbit (type circle, amplitude C, frequency f).
  Orbit orbit() const;
  Eigen::Vector2d contactAt(double tS) const;  // Xc(t), mm
  Eigen::Vector2d inputAt(double tS) const;    // u(t) = (z1, z2), mm, from the sinusoids
  Eigen::Vector3d axisAt(double tS) const;     // n_r(t), unit
};

// Never throws; invalid input gives ok = false and the reason.
SpinPlan planSpin(const SpinRequest& request);

// Largest finger amplitude P (mm) that omega needs at frequency f, same formulas as planSpin.
double spinAmplitudeMm(const SpinRequest& request, double fHz);

}  // namespace ballcloth::model
