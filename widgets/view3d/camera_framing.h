// Places a perspective camera so that a set of spheres fills the image, for the 3-D view's presets.
// VTK's own ResetCamera() fits the bounding sphere of the scene to the vertical field of view only,
// so in a view narrower than it is tall the sides are cut off. Here each side of the view frustum
// is fitted separately: seen along the view direction, a sphere (centre p, radius rho) is inside
// the frustum of half-angle tangent t when, with the camera at lateral offset A and depth C
// (coordinates along the image's right, up and forward axes),
//     |p_right - A| <= t (p_forward - C) - rho sqrt(1 + t^2)
// and likewise for the up axis. For each axis the constraints of all spheres give the nearest
// camera and its centred offset in closed form; the camera takes the farther of the two axes.
// Pure geometry on Eigen, no VTK.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "widgets/view3d/camera_pose.h"

namespace ballcloth::widgets {

struct ViewSphere {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radiusMm = 0.0;
};

struct FramingView {
  Eigen::Vector3d towardsCamera = Eigen::Vector3d::UnitZ();  // from the scene to the camera
  Eigen::Vector3d viewUp = Eigen::Vector3d::UnitZ();  // made orthogonal to the view direction
  double viewAngleDeg = 30.0;  // vertical field of view, as VTK's camera has it
  double aspect = 1.0;         // image width / height
  // Fraction of the half-width and of the half-height left free on each side (0..0.9).
  double margin = 0.1;
};

// The nearest camera looking along -towardsCamera that shows every sphere inside the margin. The
// focal point lies on the view axis at the depth of the middle of the spheres (where the mouse
// orbits about). Throws std::invalid_argument for no spheres, a non-finite or negative input, an
// angle outside (0, 180), an aspect <= 0, or an up vector parallel to the view direction.
CameraPose frameSpheres(const std::vector<ViewSphere>& spheres, const FramingView& view);

// How far into the image the spheres reach with this camera: the largest, over spheres and the two
// image axes, of the tangent of the angle from the view axis to the sphere's far edge divided by
// the tangent of the half field of view. 1 touches an edge of the image, > 1 is cut off; infinity
// when a sphere is behind the camera or contains it.
double viewFill(const CameraPose& pose, const std::vector<ViewSphere>& spheres, double viewAngleDeg,
                double aspect);

}  // namespace ballcloth::widgets
