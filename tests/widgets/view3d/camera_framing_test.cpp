// The preset framing's geometry against an independent projection: every sphere's silhouette,
// sampled on the sphere and projected through a pinhole camera built from the pose, lies inside
// the image with the margin asked for, and the binding side touches it (the framing is tight).
#include "widgets/view3d/camera_framing.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ballcloth::widgets {
namespace {

// Largest |x| / half-width and |y| / half-height of points sampled densely on the spheres, through
// a pinhole camera at pose with the given vertical field of view.
Eigen::Vector2d sampledReach(const CameraPose& pose, const std::vector<ViewSphere>& spheres,
                             double viewAngleDeg, double aspect) {
  const Eigen::Vector3d f = (pose.focalPoint - pose.position).normalized();
  const Eigen::Vector3d u = (pose.viewUp - pose.viewUp.dot(f) * f).normalized();
  const Eigen::Vector3d r = f.cross(u);
  const double tanV = std::tan(viewAngleDeg * M_PI / 360.0);
  Eigen::Vector2d reach = Eigen::Vector2d::Zero();
  for (const ViewSphere& s : spheres) {
    for (int i = 0; i <= 90; ++i) {
      const double theta = M_PI * i / 90;
      for (int j = 0; j < 180; ++j) {
        const double phi = 2 * M_PI * j / 180;
        const Eigen::Vector3d p =
            s.centre + s.radiusMm * Eigen::Vector3d(std::sin(theta) * std::cos(phi),
                                                    std::sin(theta) * std::sin(phi),
                                                    std::cos(theta));
        const Eigen::Vector3d d = p - pose.position;
        const double z = d.dot(f);
        reach.x() = std::max(reach.x(), std::abs(d.dot(r)) / z / (tanV * aspect));
        reach.y() = std::max(reach.y(), std::abs(d.dot(u)) / z / tanV);
      }
    }
  }
  return reach;
}

// A hand-like scene: ball below three fingertips on a 75 mm triangle.
std::vector<ViewSphere> hand() {
  const double a = 75.0;
  return {{{0, 0, -45}, 30.4},
          {{-a / 2, -std::sqrt(3) * a / 6, 12}, 4},
          {{a / 2, -std::sqrt(3) * a / 6, -12}, 4},
          {{0, std::sqrt(3) * a / 3, 0}, 4}};
}

FramingView viewFrom(const Eigen::Vector3d& towards, const Eigen::Vector3d& up, double aspect) {
  FramingView v;
  v.towardsCamera = towards;
  v.viewUp = up;
  v.viewAngleDeg = 30.0;
  v.aspect = aspect;
  v.margin = 0.12;
  return v;
}

TEST(CameraFraming, EverySphereIsInsideTheMarginAndTheBindingSideTouchesIt) {
  const double elev = 62.0 * M_PI / 180.0;
  const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> directions = {
      {{0, -std::cos(elev), std::sin(elev)}, Eigen::Vector3d::UnitZ()},
      {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY()},
      {{std::cos(0.35), 0, std::sin(0.35)}, Eigen::Vector3d::UnitZ()},
      {{0.3, -0.5, 0.8}, {0.1, 0.2, 1.0}}};
  for (const auto& [towards, up] : directions) {
    for (double aspect : {300.0 / 400.0, 640.0 / 480.0, 1600.0 / 500.0, 0.4, 1.0}) {
      const FramingView view = viewFrom(towards, up, aspect);
      const CameraPose pose = frameSpheres(hand(), view);
      const Eigen::Vector2d reach = sampledReach(pose, hand(), view.viewAngleDeg, aspect);
      SCOPED_TRACE(::testing::Message()
                   << "towards " << towards.transpose() << " aspect " << aspect);
      // Inside the margin on both axes; the sampling of the silhouette misses at most 0.2%.
      EXPECT_LE(reach.maxCoeff(), 1 - view.margin + 1e-9);
      EXPECT_GE(reach.maxCoeff(), (1 - view.margin) * 0.998);
      // The closed-form fill agrees with the sampled one.
      EXPECT_NEAR(viewFill(pose, hand(), view.viewAngleDeg, aspect), 1 - view.margin, 1e-9);
      // Looking the way asked, up the way asked.
      EXPECT_LT(((pose.position - pose.focalPoint).normalized() - towards.normalized()).norm(),
                1e-9);
      EXPECT_GT(pose.viewUp.dot(up), 0.0);
      EXPECT_NEAR(pose.viewUp.dot(towards), 0.0, 1e-9);
    }
  }
}

TEST(CameraFraming, AWideViewIsBoundByItsHeightANarrowOneByItsWidth) {
  const FramingView wide = viewFrom(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), 4.0);
  const FramingView narrow = viewFrom(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), 0.25);
  const Eigen::Vector2d wideReach = sampledReach(frameSpheres(hand(), wide), hand(), 30, 4.0);
  const Eigen::Vector2d narrowReach = sampledReach(frameSpheres(hand(), narrow), hand(), 30, 0.25);
  EXPECT_GT(wideReach.y(), wideReach.x());
  EXPECT_GT(narrowReach.x(), narrowReach.y());
  // The narrow view stands farther back: the same hand across a quarter of the height.
  EXPECT_GT((frameSpheres(hand(), narrow).position).z(), (frameSpheres(hand(), wide).position).z());
}

TEST(CameraFraming, ASingleSphereIsCentred) {
  const std::vector<ViewSphere> one = {{{10, -20, 5}, 7}};
  const CameraPose pose = frameSpheres(one, viewFrom({0.2, -0.4, 0.9}, {0, 0, 1}, 1.5));
  const Eigen::Vector3d axis = (pose.focalPoint - pose.position).normalized();
  const Eigen::Vector3d toCentre = one[0].centre - pose.position;
  EXPECT_LT((toCentre - toCentre.dot(axis) * axis).norm(), 1e-9);
  // Fitted to the height (aspect > 1): sin(half angle of the sphere) = r / distance.
  const double tanHalf = std::tan(15.0 * M_PI / 180.0) * (1 - 0.12);
  EXPECT_NEAR(toCentre.norm(), 7.0 / std::sin(std::atan(tanHalf)), 1e-9);
}

TEST(CameraFraming, ViewFillIsInfiniteForASphereBehindOrAroundTheCamera) {
  CameraPose pose;
  pose.position = {0, 0, 100};
  pose.focalPoint = {0, 0, 0};
  pose.viewUp = {0, 1, 0};
  EXPECT_EQ(viewFill(pose, {{{0, 0, 150}, 1}}, 30, 1), std::numeric_limits<double>::infinity());
  EXPECT_EQ(viewFill(pose, {{{0, 0, 98}, 5}}, 30, 1), std::numeric_limits<double>::infinity());
  EXPECT_NEAR(viewFill(pose, {{{0, 0, 0}, 0}}, 30, 1), 0.0, 1e-12);
}

TEST(CameraFraming, BadInputIsRefusedWithAReason) {
  const FramingView ok = viewFrom(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), 1.0);
  EXPECT_THROW(frameSpheres({}, ok), std::invalid_argument);
  FramingView parallel = ok;
  parallel.viewUp = Eigen::Vector3d::UnitZ();
  EXPECT_THROW(frameSpheres(hand(), parallel), std::invalid_argument);
  FramingView flat = ok;
  flat.aspect = 0;
  EXPECT_THROW(frameSpheres(hand(), flat), std::invalid_argument);
  FramingView wideOpen = ok;
  wideOpen.viewAngleDeg = 180;
  EXPECT_THROW(frameSpheres(hand(), wideOpen), std::invalid_argument);
  EXPECT_THROW(frameSpheres({{{0, 0, std::nan("")}, 1}}, ok), std::invalid_argument);
  EXPECT_THROW(frameSpheres({{{0, 0, 0}, -1}}, ok), std::invalid_argument);
}

}  // namespace
}  // namespace ballcloth::widgets
