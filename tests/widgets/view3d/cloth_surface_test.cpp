// The cloth mesh against the model curves it is built from (no rendering needed).
#include <gtest/gtest.h>

#include <algorithm>
#include <vtkCellArray.h>
#include <vtkPolyData.h>

#include "tests/widgets/scene_support.h"
#include "widgets/view3d/cloth_surface.h"

namespace ballcloth::widgets {
namespace {

Eigen::Vector3d point(vtkPolyData* p, vtkIdType i) {
  double x[3];
  p->GetPoint(i, x);
  return {x[0], x[1], x[2]};
}

// Distance from q to the polyline c.
double distanceToPolyline(const Eigen::Vector3d& q, const std::vector<Eigen::Vector3d>& c) {
  double best = 1e300;
  for (std::size_t i = 1; i < c.size(); ++i) {
    const Eigen::Vector3d d = c[i] - c[i - 1];
    const double t = std::clamp((q - c[i - 1]).dot(d) / d.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (c[i - 1] + t * d - q).norm());
  }
  return best;
}

class ClothSurfaceTest : public ::testing::TestWithParam<Eigen::Vector2d> {};

TEST_P(ClothSurfaceTest, FollowsTheCurvesStaysOutsideTheBallAndEndsOnTheEdges) {
  const model::Equilibrium eq = testing::solvedEquilibrium(GetParam());
  ASSERT_TRUE(eq.ok());
  const double R = testing::benchParams().R;
  const int along = 40, across = 10;
  auto poly = buildClothSurface(eq, R, along, across);
  ASSERT_EQ(poly->GetNumberOfPoints(), 3 * along * across);
  // Two triangles per quad except one per quad in the first row, which meets at the lowest point.
  EXPECT_EQ(poly->GetNumberOfPolys(), 3 * (2 * (along - 1) * (across - 1) - (across - 1)));

  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i) {
    ASSERT_GE((point(poly, i) - eq.xG).norm(), R * (1 - 1e-9)) << "vertex " << i << " in the ball";
  }
  for (int fan = 0; fan < 3; ++fan) {
    const auto& ci = eq.curves[fan];
    const auto& cj = eq.curves[(fan + 1) % 3];
    const vtkIdType base = fan * along * across;
    for (int a = 0; a < along; ++a) {
      // Edges t = 0 and t = 1 of fan i lie on model curves i and i + 1 (to the 1.2% clearance
      // the cloth keeps off the ball, 0.4 mm at R = 30).
      EXPECT_LT(distanceToPolyline(point(poly, base + a * across), ci), 0.02 * R);
      EXPECT_LT(distanceToPolyline(point(poly, base + a * across + across - 1), cj), 0.02 * R);
    }
    // The far row is the straight cloth edge between the two anchors (to vtkPoints' float
    // precision, 1e-7 relative).
    const Eigen::Vector3d xi = ci.back(), xj = cj.back();
    for (int b = 0; b < across; ++b) {
      const Eigen::Vector3d q = point(poly, base + (along - 1) * across + b);
      EXPECT_LT(distanceToPolyline(q, {xi, xj}), 1e-5);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Inputs, ClothSurfaceTest,
                         ::testing::Values(Eigen::Vector2d(0, 0), Eigen::Vector2d(18, -18),
                                           Eigen::Vector2d(-20, 10)));

TEST(ClothSurface, EmptyWithoutAnEquilibrium) {
  model::Equilibrium bad;
  EXPECT_EQ(buildClothSurface(bad, 30.0)->GetNumberOfPoints(), 0);
}

}  // namespace
}  // namespace ballcloth::widgets
