// One strand of the simplified cloth shape (docs/model.md section 2) as a function of the vector
// r = x_i - xG from the ball's centre to anchor i:
//
//   L(r) = R gamma + sqrt(d^2 - R^2),   gamma = pi/2 + atan2(r_z, h) - acos(R / d),
//   d = |r|,  h = |(r_x, r_y)|
//
// is the cloth length from the ball's lowest point, over an arc of angle gamma on the ball in the
// vertical plane through xG and x_i, to the tangent point, then straight to the anchor. Its
// gradient is the unit tangent of the straight part, pointing from the tangent point to the anchor:
//
//   dL/dr = t = ( R (-r_z r_x / h, -r_z r_y / h, h) + s r ) / d^2,   s = sqrt(d^2 - R^2),
//
// (d/dd of -R acos(R/d) + s is s/d, and grad atan2(r_z, h) is the unit vector normal to r in that
// plane over d). A taut strand pulls the ball along t with its tension, so the ball is in
// equilibrium when sum_i T_i t_i = M g e_z.
//
// Templated so that ceres::Jet evaluates the Hessian dt/dr exactly.
#pragma once

#include <cmath>
#include <numbers>

namespace ballcloth::model {

// Wrap angle gamma of a strand from r = x_i - xG (needs d > R and h > 0).
template <typename T>
T strandGamma(const T* r, double R) {
  using std::acos;
  using std::atan2;
  using std::sqrt;
  const T h = sqrt(r[0] * r[0] + r[1] * r[1]);
  const T d = sqrt(h * h + r[2] * r[2]);
  return T(std::numbers::pi / 2) + atan2(r[2], h) - acos(T(R) / d);
}

// Strand length L(r) (needs d > R and h > 0).
template <typename T>
T strandLength(const T* r, double R) {
  using std::sqrt;
  const T d2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
  return T(R) * strandGamma(r, R) + sqrt(d2 - T(R * R));
}

// Unit tangent t = dL/dr of the straight part of the strand (needs d > R and h > 0).
template <typename T>
void strandTangent(const T* r, double R, T* t) {
  using std::sqrt;
  const T h2 = r[0] * r[0] + r[1] * r[1];
  const T h = sqrt(h2);
  const T d2 = h2 + r[2] * r[2];
  const T s = sqrt(d2 - T(R * R));
  const T c = T(R) * r[2] / h;
  t[0] = (s * r[0] - c * r[0]) / d2;
  t[1] = (s * r[1] - c * r[1]) / d2;
  t[2] = (T(R) * h + s * r[2]) / d2;
}

}  // namespace ballcloth::model
