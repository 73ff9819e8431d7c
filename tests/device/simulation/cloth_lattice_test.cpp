#include "device/simulation/cloth_lattice.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

namespace ballcloth::device {
namespace {

const double kS3 = std::sqrt(3.0);

double cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
  return u.x() * v.y() - u.y() * v.x();
}

// Inside the cloth triangle of side A (or on its boundary).
bool inCloth(const Eigen::Vector2d& X, double A) {
  const double tol = 1e-9 * A;
  return X.y() >= -kS3 * A / 6 - tol && X.y() <= kS3 * A / 3 + tol &&
         kS3 * std::abs(X.x()) <= kS3 * A / 3 - X.y() + tol;
}

TEST(ClothLattice, CountsFollowTheTriangularNumbers) {
  // Nodes 3n(n+1)/2 + 1: n = 9 gives the 136 of a 9.6 mm lattice on the 150 mm cloth.
  for (int n : {2, 3, 5, 7, 9, 12}) {
    const ClothLattice lattice(150.0, n, 3);
    EXPECT_EQ(lattice.nodes().size(), static_cast<std::size_t>(3 * n * (n + 1) / 2 + 1)) << n;
    EXPECT_NEAR(lattice.spacingMm(), 150.0 / (kS3 * n), 1e-12);
  }
  EXPECT_EQ(ClothLattice(150.0, 9, 1).nodes().size(), 136u);
}

TEST(ClothLattice, CornersAreTheClothsVertices) {
  const double A = 150.0;
  const ClothLattice lattice(A, 7, 3);
  const auto& X = lattice.nodes();
  const auto& c = lattice.corners();
  EXPECT_NEAR((X[c[0]] - Eigen::Vector2d(-A / 2, -kS3 * A / 6)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((X[c[1]] - Eigen::Vector2d(A / 2, -kS3 * A / 6)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((X[c[2]] - Eigen::Vector2d(0.0, kS3 * A / 3)).norm(), 0.0, 1e-9);
  EXPECT_TRUE(lattice.isCorner(c[1]));
  int corners = 0;
  for (std::size_t k = 0; k < X.size(); ++k) corners += lattice.isCorner(static_cast<int>(k));
  EXPECT_EQ(corners, 3);
  // The centroid is a node, and every node lies in the cloth.
  bool centroid = false;
  for (const auto& node : X) {
    EXPECT_TRUE(inCloth(node, A)) << node.transpose();
    centroid = centroid || node.norm() < 1e-9;
  }
  EXPECT_TRUE(centroid);
}

TEST(ClothLattice, MembersHaveTheirShellsLengthsAndNoDuplicates) {
  const ClothLattice lattice(150.0, 6, ClothLattice::kMaxShells);
  const double h = lattice.spacingMm();
  // Squared lengths of the shells in h^2: every lattice distance between h and √21 h except the
  // 2 h and 3 h of collinear chains of shorter members.
  const double squared[] = {0, 1, 3, 7, 13, 19, 21};
  std::set<std::pair<int, int>> seen;
  int perShell[7] = {};
  for (const auto& m : lattice.members()) {
    const double length = (lattice.nodes()[m.to] - lattice.nodes()[m.from]).norm();
    EXPECT_NEAR(m.restLengthMm, length, 1e-12);
    EXPECT_NEAR(length, std::sqrt(squared[m.shell]) * h, 1e-9) << m.shell;
    EXPECT_TRUE(seen.insert({std::min(m.from, m.to), std::max(m.from, m.to)}).second);
    ++perShell[m.shell];
  }
  // Every pair of nodes at a shell's distance is a member: count them by brute force.
  int expected[7] = {};
  const auto& X = lattice.nodes();
  for (std::size_t a = 0; a < X.size(); ++a) {
    for (std::size_t b = a + 1; b < X.size(); ++b) {
      const double d2 = (X[a] - X[b]).squaredNorm() / (h * h);
      for (int s = 1; s <= 6; ++s) expected[s] += std::abs(d2 - squared[s]) < 1e-6;
    }
  }
  for (int s = 1; s <= 6; ++s) {
    EXPECT_EQ(perShell[s], expected[s]) << s;
    EXPECT_GT(perShell[s], 0) << s;
  }
  // Fewer shells, only the first ones.
  const ClothLattice firstShell(150.0, 6, 1);
  for (const auto& m : firstShell.members()) EXPECT_EQ(m.shell, 1);
  EXPECT_EQ(ClothLattice(150.0, 6, 2).members().size(),
            static_cast<std::size_t>(perShell[1] + perShell[2]));
}

TEST(ClothLattice, TrianglesCoverTheClothExactlyAndCounterClockwise) {
  const double A = 150.0;
  for (int n : {2, 5, 9}) {
    const ClothLattice lattice(A, n, 1);
    double area = 0.0;
    for (const auto& t : lattice.triangles()) {
      const auto& X = lattice.nodes();
      const double twice = cross(X[t[1]] - X[t[0]], X[t[2]] - X[t[0]]);
      EXPECT_GT(twice, 0.0);
      area += 0.5 * twice;
    }
    EXPECT_NEAR(area, kS3 / 4 * A * A, 1e-9 * A * A) << n;
    // No overlap: total area equals the cloth's, and points all over it are found in exactly one
    // triangle's interior (off the edges).
    int found = 0;
    for (double x = -A / 2 + 0.37; x < A / 2; x += 3.1) {
      for (double y = -kS3 * A / 6 + 0.23; y < kS3 * A / 3; y += 2.9) {
        const Eigen::Vector2d X(x, y);
        int holders = 0;
        for (const auto& t : lattice.triangles()) {
          const auto w =
              barycentric(X, lattice.nodes()[t[0]], lattice.nodes()[t[1]], lattice.nodes()[t[2]]);
          holders += w && w->minCoeff() > 1e-9;
        }
        if (inCloth(X, A)) {
          EXPECT_LE(holders, 1);
          found += holders;
          EXPECT_TRUE(lattice.locateFlat(X)) << X.transpose();
        } else {
          EXPECT_EQ(holders, 0);
          EXPECT_FALSE(lattice.locateFlat(X)) << X.transpose();
        }
      }
    }
    EXPECT_GT(found, 100);
  }
}

TEST(ClothLattice, LocatingAFlatPointInterpolatesItBack) {
  const ClothLattice lattice(150.0, 7, 3);
  for (const Eigen::Vector2d& X : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(12.3, -4.5),
                                   Eigen::Vector2d(-30.0, -40.0), Eigen::Vector2d(0.0, 80.0)}) {
    const auto at = lattice.locateFlat(X);
    ASSERT_TRUE(at) << X.transpose();
    const auto& t = lattice.triangles()[at->triangle];
    const Eigen::Vector2d back = at->weights[0] * lattice.nodes()[t[0]] +
                                 at->weights[1] * lattice.nodes()[t[1]] +
                                 at->weights[2] * lattice.nodes()[t[2]];
    EXPECT_NEAR((back - X).norm(), 0.0, 1e-9);
    EXPECT_NEAR(at->weights.sum(), 1.0, 1e-12);
  }
}

TEST(ClothLattice, RefusesAnUnusableLattice) {
  EXPECT_THROW(ClothLattice(150.0, 1, 3), std::invalid_argument);
  EXPECT_THROW(ClothLattice(150.0, 7, 0), std::invalid_argument);
  EXPECT_THROW(ClothLattice(150.0, 7, ClothLattice::kMaxShells + 1), std::invalid_argument);
  EXPECT_THROW(ClothLattice(-1.0, 7, 3), std::invalid_argument);
  EXPECT_THROW(ClothLattice(std::nan(""), 7, 3), std::invalid_argument);
  EXPECT_FALSE(barycentric({0, 0}, {0, 0}, {1, 1}, {2, 2}));
}

}  // namespace
}  // namespace ballcloth::device
