// Parameters of the ball-on-cloth model (docs/model.md sections 1 and 8), with validation.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace ballcloth::model {

// Geometry and physical constants of one bench set-up. Lengths in mm.
struct Params {
  double a = 75.0;      // anchor (fingertip) triangle side, mm; the bench sets 35..105
  double A = 150.0;     // cloth triangle side, mm
  double R = 30.0;      // ball radius, mm
  double massKg = 0.1;  // ball mass M
  double gMPerS2 = 9.81;
  double z3 = 0.0;  // height of the fixed back anchor, mm

  friend bool operator==(const Params&, const Params&) = default;
};

// The grid of inputs z1, z2 in {-range, -range + step, ..., range} used for the linear fit.
struct Grid {
  double range = 20.0;
  double step = 4.0;
};

// Why a Params cannot describe a taut cloth that holds the ball, as data, so a UI can word it in
// its own language; text() gives the English message validate() returns.
enum class ParamsField { kA, kClothA, kR, kMass, kGravity, kZ3 };
enum class ParamsProblemKind {
  kNotFinite,      // field is NaN or infinite
  kNotPositive,    // field must be > 0
  kClothTooSmall,  // A <= a: the cloth is no larger than the fingertip triangle
};
struct ParamsProblem {
  ParamsProblemKind kind = ParamsProblemKind::kNotFinite;
  ParamsField field = ParamsField::kA;  // kNotFinite, kNotPositive
  double value = 0.0;                   // the field's value (kClothTooSmall: A)
};

// The necessary condition for a taut cloth to cradle the ball: A > a (params.cpp explains it).
inline bool clothCanHoldBall(const Params& p) { return p.A > p.a; }
// The first problem of p, in the order a, A, R, M, g, z3, then A > a; nothing when p is usable.
std::optional<ParamsProblem> checkParams(const Params& p);
// The English message of a problem of p, naming the offending value.
std::string text(const ParamsProblem& problem, const Params& p);
// Returns a message naming the offending value, or nothing when p can describe a taut cloth that
// holds the ball: text(*checkParams(p), p).
std::optional<std::string> validate(const Params& p);
std::optional<std::string> validate(const Grid& g);

// The values -range, -range + step, ..., range of a valid grid, in increasing order.
std::vector<double> gridValues(const Grid& g);

}  // namespace ballcloth::model
