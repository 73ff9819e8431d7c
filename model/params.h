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
};

// The grid of inputs z1, z2 in {-range, -range + step, ..., range} used for the linear fit.
struct Grid {
  double range = 20.0;
  double step = 4.0;
};

// Returns a message naming the offending value, or nothing when p can describe a taut cloth that
// holds the ball.
// The necessary condition for a taut cloth to cradle the ball: A > a (validate() explains it).
inline bool clothCanHoldBall(const Params& p) { return p.A > p.a; }
std::optional<std::string> validate(const Params& p);
std::optional<std::string> validate(const Grid& g);

// The values -range, -range + step, ..., range of a valid grid, in increasing order.
std::vector<double> gridValues(const Grid& g);

}  // namespace ballcloth::model
