// Static equilibrium of the ball on the cloth (docs/model.md sections 2 and 3): the configuration
// q = (Xc, xG, l, gamma) that minimises the potential energy U = M g zG subject to the nine cloth
// constraints G_1..G_9 = 0, for anchor heights u = (z1, z2) with z3 fixed.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "model/equilibrium_reason.h"
#include "model/params.h"

namespace ballcloth::model {

enum class EquilibriumStatus {
  kOk,
  kInvalidParams,  // Params failed validate()
  kInvalidInput,   // u not finite
  kNoEquilibrium,  // no taut configuration exists or the solver found none; reason says which
};

struct Equilibrium {
  EquilibriumStatus status = EquilibriumStatus::kNoEquilibrium;
  std::string reason;        // English, = describe(why); empty when ok
  NoEquilibriumReason why;   // the same as data, for front ends that word it themselves
  Eigen::Vector2d u{0, 0};   // the input solved for (z1, z2)
  Eigen::Vector2d Xc{0, 0};  // cloth coordinates of the contact (lowest) point
  Eigen::Vector3d xG{0, 0, 0};
  Eigen::Vector3d l{0, 0, 0};      // flat-cloth lengths |X_i - Xc|
  Eigen::Vector3d gamma{0, 0, 0};  // wrap angles on the ball, rad
  // For drawing: each curve from the ball's lowest point over the arc to the tangent point, then
  // straight to anchor i, in the base frame.
  std::array<std::vector<Eigen::Vector3d>, 3> curves;
  int iterations = 0;
  double maxResidualMm = 0.0;  // largest |G_i| at the solution
  // Tension of each strand, N (sum_i T_i t_i = M g e_z, t_i the strand's unit tangent at its
  // anchor); all positive at a taut equilibrium.
  Eigen::Vector3d tensionN{0, 0, 0};

  bool ok() const { return status == EquilibriumStatus::kOk; }
};

// Anchor positions x_i in the base frame and X_i in the flat cloth (section 1). The index i is
// 0-based: i = 0, 1, 2 is anchor 1, 2, 3 of docs/model.md (same order as l, gamma and curves). The
// heights are z1 = u[0], z2 = u[1] and z3 = p.z3.
Eigen::Vector3d anchorBase(const Params& p, int i, const Eigen::Vector2d& u);
Eigen::Vector2d anchorCloth(const Params& p, int i);

// The nine residuals of section 2 at q = (Xc, xG, l, gamma), mm:
//   G_i     = l_i - |X_i - Xc|
//   G_{i+3} = (l_i - R gamma_i) cos(gamma_i) + R sin(gamma_i) - h_i
//   G_{i+6} = (l_i - R gamma_i) sin(gamma_i) - R cos(gamma_i) - (z_i - zG)
// in the order G_1..G_9 (0-based here).
Eigen::Matrix<double, 9, 1> constraintResiduals(const Params& p, const Equilibrium& q);

// The 3-D polyline of strand i (0-based) for drawing: arcPoints points on the ball from the lowest
// point to the tangent point (arc angle q.gamma[i] in the vertical plane through q.xG and x_i),
// then the anchor x_i.
std::vector<Eigen::Vector3d> strandCurve(const Params& p, const Equilibrium& q, int i,
                                         int arcPoints = 16);

}  // namespace ballcloth::model
