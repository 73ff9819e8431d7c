// Where a camera stands and looks, base frame, mm: what the 3-D view saves and restores, and what
// the preset framings compute. A plain value with no VTK, so settings and menus can hold one
// without pulling the renderer in.
#pragma once

#include <Eigen/Core>

namespace ballcloth::widgets {

struct CameraPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d focalPoint = Eigen::Vector3d::Zero();
  Eigen::Vector3d viewUp = Eigen::Vector3d::UnitZ();
};

}  // namespace ballcloth::widgets
