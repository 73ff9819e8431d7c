#include "widgets/view3d/camera_framing.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ballcloth::widgets {

namespace {

constexpr double kDegToRad = M_PI / 180.0;

// The image axes of a camera looking along forward with the given up: right, up, forward, as VTK
// builds them (right = direction of projection x view up).
struct ImageAxes {
  Eigen::Vector3d right, up, forward;
};

ImageAxes imageAxes(const Eigen::Vector3d& forward, const Eigen::Vector3d& viewUp) {
  ImageAxes axes;
  axes.forward = forward.normalized();
  const Eigen::Vector3d up = viewUp - viewUp.dot(axes.forward) * axes.forward;
  if (!(up.norm() > 1e-9 * viewUp.norm())) {
    throw std::invalid_argument("camera framing: the view-up is parallel to the view direction");
  }
  axes.up = up.normalized();
  axes.right = axes.forward.cross(axes.up);
  return axes;
}

// Along one image axis with half-angle tangent t: the nearest camera depth and its offset on that
// axis. Each sphere i asks for depth <= f_i - k_i -+ (x_i - offset) / t with
// k_i = rho_i sqrt(1 + t^2) / t; the two lower envelopes meet at the returned point.
struct AxisFit {
  double depth;
  double offset;
};

AxisFit fitAxis(const std::vector<ViewSphere>& spheres, const ImageAxes& axes,
                const Eigen::Vector3d& axis, double t) {
  double m1 = std::numeric_limits<double>::infinity();
  double m2 = m1;
  const double k = std::sqrt(1 + t * t) / t;
  for (const ViewSphere& s : spheres) {
    const double f = s.centre.dot(axes.forward) - s.radiusMm * k;
    const double x = s.centre.dot(axis);
    m1 = std::min(m1, f - x / t);
    m2 = std::min(m2, f + x / t);
  }
  return {(m1 + m2) / 2, t * (m2 - m1) / 2};
}

}  // namespace

CameraPose frameSpheres(const std::vector<ViewSphere>& spheres, const FramingView& view) {
  if (spheres.empty()) throw std::invalid_argument("camera framing: no spheres to frame");
  for (const ViewSphere& s : spheres) {
    if (!s.centre.allFinite() || !(s.radiusMm >= 0) || !std::isfinite(s.radiusMm)) {
      throw std::invalid_argument("camera framing: a sphere is not finite or has radius < 0");
    }
  }
  if (!(view.viewAngleDeg > 0 && view.viewAngleDeg < 180) || !(view.aspect > 0) ||
      !std::isfinite(view.aspect) || !(view.margin >= 0 && view.margin <= 0.9) ||
      !view.towardsCamera.allFinite() || !(view.towardsCamera.norm() > 0) ||
      !view.viewUp.allFinite()) {
    throw std::invalid_argument(
        "camera framing: needs a view angle in (0, 180) degrees, an aspect > 0, a margin in "
        "0..0.9 and finite directions");
  }
  const ImageAxes axes = imageAxes(-view.towardsCamera, view.viewUp);
  const double tanV = std::tan(view.viewAngleDeg * kDegToRad / 2) * (1 - view.margin);
  const double tanH = tanV * view.aspect;
  const AxisFit h = fitAxis(spheres, axes, axes.right, tanH);
  const AxisFit v = fitAxis(spheres, axes, axes.up, tanV);
  // The binding axis sets the depth; the other axis has room to spare and stays centred (its
  // centred offset does not depend on the depth).
  const double depth = std::min(h.depth, v.depth);

  double nearest = std::numeric_limits<double>::infinity();
  double farthest = -nearest;
  for (const ViewSphere& s : spheres) {
    const double f = s.centre.dot(axes.forward);
    nearest = std::min(nearest, f - s.radiusMm);
    farthest = std::max(farthest, f + s.radiusMm);
  }
  CameraPose pose;
  pose.position = h.offset * axes.right + v.offset * axes.up + depth * axes.forward;
  pose.focalPoint = pose.position + ((nearest + farthest) / 2 - depth) * axes.forward;
  pose.viewUp = axes.up;
  return pose;
}

double viewFill(const CameraPose& pose, const std::vector<ViewSphere>& spheres, double viewAngleDeg,
                double aspect) {
  const ImageAxes axes = imageAxes(pose.focalPoint - pose.position, pose.viewUp);
  const double tanV = std::tan(viewAngleDeg * kDegToRad / 2);
  const double tanH = tanV * aspect;
  double fill = 0.0;
  for (const ViewSphere& s : spheres) {
    const Eigen::Vector3d d = s.centre - pose.position;
    const double z = d.dot(axes.forward);
    for (const auto& [axis, tanHalf] : {std::pair{axes.right, tanH}, std::pair{axes.up, tanV}}) {
      const double x = std::abs(d.dot(axis));
      const double r = std::hypot(x, z);
      if (z <= 0 || r <= s.radiusMm) return std::numeric_limits<double>::infinity();
      const double edge = std::atan2(x, z) + std::asin(s.radiusMm / r);
      if (edge >= M_PI / 2) return std::numeric_limits<double>::infinity();
      fill = std::max(fill, std::tan(edge) / tanHalf);
    }
  }
  return fill;
}

}  // namespace ballcloth::widgets
