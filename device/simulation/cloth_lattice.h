// The physics cloth's lattice, pure geometry: particle nodes, the members joining them and the
// triangles between them, all in the flat-cloth frame Σ_cloth of docs/model.md section 1
// (centroid at the origin, corners X1 = (-A/2, -√3A/6), X2 = (A/2, -√3A/6), X3 = (0, √3A/3)).
//
// The lattice is triangular with spacing h = (√3 A / 3) / n: n steps from the centroid to each
// corner. Its lines run from the centroid to the corners (directions 90°, 210° and 330°, and the
// lines at 30°, 150° and 270° between them), so the cloth's sides are perpendicular to lattice
// lines and every corner is a node. Node (i, j) sits at i a + j b with a = h (0, 1) and
// b = h (√3/2, -1/2); it lies in the cloth when 2i - j >= -n (side X1X2), i + j <= n (side X2X3)
// and i - 2j <= n (side X3X1). The orientation matters: with lattice lines parallel to the sides,
// the lines to the corners are bias directions in which the lattice stretches by folding.
//
// Members: shell s joins the nodes at the s-th distance of a primitive lattice vector (no node in
// between): h (the lattice edges), √3 h (across each pair of triangles: shear, and the cloth's
// sides between boundary nodes), √7 h, √13 h, √19 h, √21 h. A member's length in the flat cloth is
// its rest length. Members cap how far apart two nodes can move by the shortest chain of members
// between them, which exceeds their flat distance in directions between the members'; more shells
// bring that closer to a continuum cloth, whose points never part beyond their flat distance.
//
// Triangles cover the cloth exactly: the lattice's elementary triangles, plus along each side one
// obtuse triangle (two boundary nodes √3 h apart and the interior node beside both), all listed
// counter-clockwise in the flat frame.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

namespace ballcloth::device {

struct ClothMember {
  int from = 0;
  int to = 0;
  double restLengthMm = 0.0;
  int shell = 1;  // 1: h, 2: √3 h, 3: √7 h, 4: √13 h, 5: √19 h, 6: √21 h
};

// Barycentric location of a flat-cloth point in the lattice: triangle index and weights of its
// three nodes (sum 1, all >= 0 inside).
struct LatticeLocation {
  int triangle = -1;
  Eigen::Vector3d weights{0, 0, 0};
};

class ClothLattice {
 public:
  static constexpr int kMaxShells = 6;

  // A lattice of the cloth of side A (mm) with `divisions` steps from the centroid to a corner
  // (2 to 64), and member shells 1..shells (1 to kMaxShells). Throws std::invalid_argument
  // otherwise.
  ClothLattice(double A, int divisions, int shells);

  double sideMm() const { return A_; }
  int divisions() const { return n_; }
  int shells() const { return shells_; }
  double spacingMm() const { return h_; }

  // Flat-cloth positions of the nodes, mm.
  const std::vector<Eigen::Vector2d>& nodes() const { return nodes_; }
  // Node index of corner X1, X2, X3 (0-based: anchor 1, 2, 3 of docs/model.md).
  const std::array<int, 3>& corners() const { return corners_; }
  bool isCorner(int node) const;
  const std::vector<ClothMember>& members() const { return members_; }
  const std::vector<std::array<int, 3>>& triangles() const { return triangles_; }

  // The triangle of the flat cloth that holds X (on an edge: the first in triangles() order), or
  // nothing outside the cloth.
  std::optional<LatticeLocation> locateFlat(const Eigen::Vector2d& Xmm) const;

 private:
  double A_;
  int n_;
  int shells_;
  double h_;
  std::vector<Eigen::Vector2d> nodes_;
  std::array<int, 3> corners_{};
  std::vector<ClothMember> members_;
  std::vector<std::array<int, 3>> triangles_;
};

// Barycentric weights of p in the 2-D triangle (a, b, c); nothing when the triangle is degenerate.
std::optional<Eigen::Vector3d> barycentric(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                           const Eigen::Vector2d& b, const Eigen::Vector2d& c);

}  // namespace ballcloth::device
