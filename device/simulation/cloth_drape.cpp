#include "device/simulation/cloth_drape.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace ballcloth::device {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Angle in [0, 2 pi).
double wrap(double angle) {
  const double w = std::fmod(angle, kTwoPi);
  return w < 0.0 ? w + kTwoPi : w;
}

// a - b in (-pi, pi].
double difference(double a, double b) {
  double d = wrap(a - b);
  return d > std::numbers::pi ? d - kTwoPi : d;
}

struct StrandEnd {
  double theta;  // flat direction from Xc to X_i
  double phi;    // base azimuth from xG to x_i
  double gamma;  // wrap angle
};

}  // namespace

std::vector<Eigen::Vector3d> drapeCloth(const ClothLattice& lattice, const model::Params& p,
                                        const model::Equilibrium& eq) {
  const Eigen::Vector2d u = eq.u;
  std::array<StrandEnd, 3> ends;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d dX = model::anchorCloth(p, i) - eq.Xc;
    const Eigen::Vector3d dx = model::anchorBase(p, i, u) - eq.xG;
    ends[i] = {wrap(std::atan2(dX.y(), dX.x())), std::atan2(dx.y(), dx.x()), eq.gamma[i]};
  }
  std::sort(ends.begin(), ends.end(),
            [](const StrandEnd& a, const StrandEnd& b) { return a.theta < b.theta; });

  const double R = p.R;
  const Eigen::Vector3d ez = Eigen::Vector3d::UnitZ();
  std::vector<Eigen::Vector3d> out;
  out.reserve(lattice.nodes().size());
  for (std::size_t k = 0; k < lattice.nodes().size(); ++k) {
    const Eigen::Vector2d d = lattice.nodes()[k] - eq.Xc;
    const double s = d.norm();
    const double theta = wrap(std::atan2(d.y(), d.x()));
    // The sector between consecutive anchor directions that holds theta.
    int from = 2;
    for (int i = 0; i < 3; ++i) {
      if (ends[i].theta <= theta) from = i;
    }
    const StrandEnd& a = ends[from];
    const StrandEnd& b = ends[(from + 1) % 3];
    const double span = wrap(b.theta - a.theta);
    const double t = span > 0.0 ? wrap(theta - a.theta) / span : 0.0;
    const double phi = a.phi + t * difference(b.phi, a.phi);
    const double gamma = a.gamma + t * (b.gamma - a.gamma);
    const Eigen::Vector3d e(std::cos(phi), std::sin(phi), 0.0);
    if (s <= R * gamma) {
      const double alpha = s / R;
      out.push_back(eq.xG + R * (std::sin(alpha) * e - std::cos(alpha) * ez));
    } else {
      const Eigen::Vector3d tangentPoint = eq.xG + R * (std::sin(gamma) * e - std::cos(gamma) * ez);
      const Eigen::Vector3d along = std::cos(gamma) * e + std::sin(gamma) * ez;
      out.push_back(tangentPoint + (s - R * gamma) * along);
    }
  }
  // The corners sit on the anchors exactly (the strands reach them to the model's residual).
  for (int i = 0; i < 3; ++i) out[lattice.corners()[i]] = model::anchorBase(p, i, u);
  return out;
}

}  // namespace ballcloth::device
