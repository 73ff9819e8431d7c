// What a simulated plant knows of its ball and a real bench never can: the ball's true contact
// point, centre and orientation at the instant of a sample. Simulation only.
//
// It travels beside the bench's samples, never inside them (Hand::takeSamplesWithTruth(),
// SessionRow::truth): the controllers and estimators receive a Sample and a BenchRow, which have
// no room for it, while the recorder writes it as the *_true columns of samples.csv and the views
// draw it. Reports and tests judge the controllers by it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <vector>

namespace ballcloth::device {

// The cloth of a plant that simulates it as a surface (the physics bench's lattice), for drawing:
// node positions in the base frame Σ (mm) and the triangles between them. The quasi-static plant
// has none: its cloth is the model's, drawn from the equilibrium at the fingertip heights.
struct ClothMesh {
  std::vector<Eigen::Vector3f> nodesMm;
  std::vector<std::array<int, 3>> triangles;  // indices into nodesMm, counter-clockwise from above
  std::array<int, 3> corners{0, 0, 0};        // the nodes fingertips 1, 2, 3 carry
};

struct PlantTruth {
  Eigen::Vector2d XcMm{0, 0};  // the cloth point touching the ball, flat-cloth frame
  // False for a truth read from a session that recorded only the contact point (the older
  // Xc_model_mm columns): then xGMm and Q are unknown (NaN).
  bool hasPose = true;
  Eigen::Vector3d xGMm{0, 0, 0};                          // ball centre, base frame Σ
  Eigen::Quaterniond Q = Eigen::Quaterniond::Identity();  // ball body -> base
  // The simulated cloth's surface at that instant, when the plant has one; not recorded.
  std::shared_ptr<const ClothMesh> cloth;
};

}  // namespace ballcloth::device
