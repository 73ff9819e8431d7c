#include "model/equilibrium.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ballcloth::model {
namespace {

// Unit directions from the centroid to the three vertices of an equilateral triangle whose side is
// parallel to x, vertex 3 on +y (docs/model.md section 1): x_i = circumradius * direction.
constexpr double kSqrt3 = 1.7320508075688772;
const Eigen::Vector2d kVertexDirection[3] = {
    {-kSqrt3 / 2.0, -0.5}, {kSqrt3 / 2.0, -0.5}, {0.0, 1.0}};

void checkIndex(int i) {
  if (i < 0 || i > 2) throw std::out_of_range("anchor index must be 0, 1 or 2");
}

}  // namespace

Eigen::Vector3d anchorBase(const Params& p, int i, const Eigen::Vector2d& u) {
  checkIndex(i);
  const Eigen::Vector2d xy = (p.a / kSqrt3) * kVertexDirection[i];
  const double z = i == 0 ? u[0] : (i == 1 ? u[1] : p.z3);
  return {xy.x(), xy.y(), z};
}

Eigen::Vector2d anchorCloth(const Params& p, int i) {
  checkIndex(i);
  return (p.A / kSqrt3) * kVertexDirection[i];
}

Eigen::Matrix<double, 9, 1> constraintResiduals(const Params& p, const Equilibrium& q) {
  Eigen::Matrix<double, 9, 1> G;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d x = anchorBase(p, i, q.u);
    const double h = (x.head<2>() - q.xG.head<2>()).norm();
    const double straight = q.l[i] - p.R * q.gamma[i];
    const double c = std::cos(q.gamma[i]);
    const double s = std::sin(q.gamma[i]);
    G[i] = q.l[i] - (anchorCloth(p, i) - q.Xc).norm();
    G[i + 3] = straight * c + p.R * s - h;
    G[i + 6] = straight * s - p.R * c - (x.z() - q.xG.z());
  }
  return G;
}

std::vector<Eigen::Vector3d> strandCurve(const Params& p, const Equilibrium& q, int i,
                                         int arcPoints) {
  const Eigen::Vector3d x = anchorBase(p, i, q.u);
  Eigen::Vector3d horizontal(x.x() - q.xG.x(), x.y() - q.xG.y(), 0.0);
  const double h = horizontal.norm();
  // An anchor straight above the centre leaves the plane undefined; any vertical plane will do.
  horizontal = h > 0.0 ? Eigen::Vector3d(horizontal / h) : Eigen::Vector3d::UnitX();
  std::vector<Eigen::Vector3d> curve;
  const int n = std::max(arcPoints, 2);
  curve.reserve(static_cast<std::size_t>(n) + 1);
  for (int j = 0; j < n; ++j) {
    const double phi = q.gamma[i] * j / (n - 1);
    curve.push_back(q.xG +
                    p.R * (std::sin(phi) * horizontal - std::cos(phi) * Eigen::Vector3d::UnitZ()));
  }
  curve.push_back(x);
  return curve;
}

}  // namespace ballcloth::model
