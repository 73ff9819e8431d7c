// Renders the real ClothView under Xvfb and checks pixels against the model: the ball's colour is
// where the camera projects xG, moving u moves it by the projected amount, rotating the ball swaps
// its octant colours, the orbits appear around the lowest point, and mouse drags move the camera.
#include "widgets/view3d/cloth_view.h"

#include <gtest/gtest.h>

#include <QDir>
#include <QImage>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <cstdio>

#include "tests/widgets/scene_support.h"

namespace ballcloth::widgets {
namespace {

using testing::solvedEquilibrium;

// Shading darkens both octant colours but keeps them red-dominant with little blue; the cloth is
// blue-dominant and the background dark grey.
bool isBall(QRgb c) { return qRed(c) > 90 && qRed(c) > 1.6 * qBlue(c) + 20; }
bool isBallA(QRgb c) { return isBall(c) && qGreen(c) < 0.55 * qRed(c); }  // red octants
bool isBallB(QRgb c) { return isBall(c) && qGreen(c) > 0.65 * qRed(c); }  // yellow octants

struct Blob {
  int count = 0;
  QPointF centroid;
  int top = -1;  // first row with a matching pixel
};

template <typename Pred>
Blob blobOf(const QImage& img, Pred pred) {
  Blob b;
  double sx = 0, sy = 0;
  for (int y = 0; y < img.height(); ++y) {
    for (int x = 0; x < img.width(); ++x) {
      if (pred(img.pixel(x, y))) {
        if (b.count == 0) b.top = y;
        ++b.count;
        sx += x;
        sy += y;
      }
    }
  }
  if (b.count > 0) b.centroid = QPointF(sx / b.count, sy / b.count);
  return b;
}

class ClothViewTest : public ::testing::Test {
 protected:
  void SetUp() override {
    view_.resize(800, 600);
    view_.setBallRadius(testing::benchParams().R);
    view_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view_));
  }

  QImage render() {
    QImage img = view_.grabFramebuffer();
    return img.convertToFormat(QImage::Format_RGB32);
  }

  ClothView view_;
};

TEST_F(ClothViewTest, BallColourIsWhereTheCameraProjectsTheCentre) {
  const model::Equilibrium eq = solvedEquilibrium({0, 0});
  ASSERT_TRUE(eq.ok());
  view_.setEquilibrium(eq);
  const QImage img = render();
  ASSERT_EQ(img.size(), view_.size() * view_.devicePixelRatio());
  const QPointF c = view_.project(eq.xG);
  ASSERT_TRUE(img.rect().contains(c.toPoint()));
  EXPECT_TRUE(isBall(img.pixel(c.toPoint()))) << std::hex << img.pixel(c.toPoint());
  // The ball's visible disk: its radius on screen is the projected R (a point R to the side).
  const Eigen::Vector3d side = eq.xG + 30.0 * Eigen::Vector3d::UnitX();
  const double rPx = std::abs(view_.project(side).x() - c.x());
  const Blob ball = blobOf(img, isBall);
  std::printf("ball disk radius %.1f px, ball pixels %d (%.0f%% of the disk)\n", rPx, ball.count,
              100.0 * ball.count / (M_PI * rPx * rPx));
  EXPECT_GT(ball.count, 0.5 * M_PI * rPx * rPx);  // the cloth hides at most half of the disk
  EXPECT_LT(ball.count, 1.1 * M_PI * rPx * rPx);
  // Well away from the ball (beyond 1.5 R on screen) nothing is ball-coloured.
  for (int y = 0; y < img.height(); y += 4) {
    for (int x = 0; x < img.width(); x += 4) {
      if (std::hypot(x - c.x(), y - c.y()) > 1.5 * rPx) {
        ASSERT_FALSE(isBall(img.pixel(x, y))) << x << "," << y;
      }
    }
  }
  QDir().mkpath(QDir::tempPath() + "/ballcloth-widgets");
  img.save(QDir::tempPath() + "/ballcloth-widgets/cloth_view_u0.png");
}

TEST_F(ClothViewTest, AtHalfRenderScaleTheImageStillFillsTheViewAndTheBallIsInPlace) {
  const model::Equilibrium eq = solvedEquilibrium({0, 0});
  view_.setEquilibrium(eq);
  const Blob full = blobOf(render(), isBall);
  view_.setRenderScale(0.5);
  EXPECT_EQ(view_.renderSize(), view_.size() * view_.devicePixelRatio() / 2);
  const QImage img = render();
  ASSERT_EQ(img.size(), view_.size() * view_.devicePixelRatio());
  EXPECT_TRUE(isBall(img.pixel(view_.project(eq.xG).toPoint())));
  const Blob half = blobOf(img, isBall);
  EXPECT_NEAR(half.count, full.count, 0.05 * full.count);
  EXPECT_NEAR(half.centroid.x(), full.centroid.x(), 2.0);
  EXPECT_NEAR(half.centroid.y(), full.centroid.y(), 2.0);
}

TEST_F(ClothViewTest, MovingTheInputMovesTheBallInTheImage) {
  const model::Equilibrium eq0 = solvedEquilibrium({0, 0});
  const model::Equilibrium eq1 = solvedEquilibrium({18, -18});
  ASSERT_TRUE(eq0.ok() && eq1.ok());
  view_.setEquilibrium(eq0);  // frames the camera once; later equilibria keep it
  const Blob b0 = blobOf(render(), isBall);
  const QPointF p0 = view_.project(eq0.xG);
  view_.setEquilibrium(eq1);
  const QImage img1 = render();
  img1.save(QDir::tempPath() + "/ballcloth-widgets/cloth_view_u18.png");
  const Blob b1 = blobOf(img1, isBall);
  const QPointF p1 = view_.project(eq1.xG);
  const QPointF expected = p1 - p0;
  const QPointF seen = b1.centroid - b0.centroid;
  ASSERT_GT(std::hypot(expected.x(), expected.y()), 8.0) << "test input moves the ball too little";
  // The visible part of the ball shifts with the ball; the cloth hides a slightly different part,
  // so allow 25% of the move plus 2 px. Vertically the cloth's front edge cuts the visible part,
  // so compare the top of the silhouette, which the cloth never covers.
  EXPECT_NEAR(seen.x(), expected.x(), 0.25 * std::abs(expected.x()) + 2.0);
  EXPECT_NEAR(b1.top - b0.top, expected.y(), 0.25 * std::abs(expected.y()) + 2.0);
  EXPECT_TRUE(isBall(img1.pixel(p1.toPoint())));
}

TEST_F(ClothViewTest, RotatingTheBallAQuarterTurnSwapsItsOctantColours) {
  const model::Equilibrium eq = solvedEquilibrium({0, 0});
  view_.setEquilibrium(eq);
  const QImage before = render();
  // A quarter turn about z maps (x, y, z) to (-y, x, z), which flips the sign of x*y*z: every
  // red octant becomes yellow and back (the tessellation maps onto itself, so shading is equal).
  view_.setBallOrientation(Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ())));
  const QImage after = render();
  int a = 0, swapped = 0;
  for (int y = 0; y < before.height(); ++y) {
    for (int x = 0; x < before.width(); ++x) {
      if (isBallA(before.pixel(x, y))) {
        ++a;
        swapped += isBallB(after.pixel(x, y)) ? 1 : 0;
      }
    }
  }
  ASSERT_GT(a, 200);
  EXPECT_GT(swapped, 0.85 * a);
  // A full turn brings back the same picture (up to rasterisation at the band edges).
  view_.setBallOrientation(Eigen::Quaterniond(Eigen::AngleAxisd(2 * M_PI, Eigen::Vector3d::UnitZ())));
  const QImage full = render();
  int diff = 0;
  for (int y = 0; y < before.height(); ++y) {
    for (int x = 0; x < before.width(); ++x) diff += before.pixel(x, y) != full.pixel(x, y) ? 1 : 0;
  }
  EXPECT_LT(diff, 0.01 * a);
}

TEST_F(ClothViewTest, OrbitsAreDrawnAroundTheLowestPoint) {
  const model::Equilibrium eq = solvedEquilibrium({0, 0});
  view_.setEquilibrium(eq);
  std::vector<Eigen::Vector2d> circle;
  for (int i = 0; i <= 100; ++i) {
    const double t = 2 * M_PI * i / 100;
    circle.emplace_back(eq.Xc.x() + 10 * std::cos(t), eq.Xc.y() - 10 * std::sin(t));
  }
  auto isReference = [](QRgb c) {
    return qGreen(c) > 100 && qGreen(c) > 1.6 * qRed(c) && qGreen(c) > 1.6 * qBlue(c);
  };
  EXPECT_EQ(blobOf(render(), isReference).count, 0);
  view_.setReferenceOrbit(circle);
  const QImage img = render();
  const Blob ref = blobOf(img, isReference);
  ASSERT_GT(ref.count, 50);
  // The circle is centred on the lowest point, so its pixels are centred on that point's image.
  const QPointF low = view_.project(eq.xG - 30.0 * Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(ref.centroid.x(), low.x(), 3.0);
  EXPECT_NEAR(ref.centroid.y(), low.y(), 3.0);
  img.save(QDir::tempPath() + "/ballcloth-widgets/cloth_view_orbit.png");
}

TEST_F(ClothViewTest, NoEquilibriumKeepsTheLastShapeAndSaysSo) {
  const model::Equilibrium eq = solvedEquilibrium({0, 0});
  view_.setEquilibrium(eq);
  model::Equilibrium bad;
  bad.status = model::EquilibriumStatus::kNoEquilibrium;
  bad.reason = "d_1 <= R";
  view_.setEquilibrium(bad);
  EXPECT_TRUE(view_.hasEquilibrium());
  EXPECT_EQ(view_.equilibrium().xG, eq.xG);
  const QImage img = render();
  // The dimmed ball still shows where it was.
  const QRgb c = img.pixel(view_.project(eq.xG).toPoint());
  EXPECT_GT(qRed(c), qBlue(c));
  // The message is drawn in orange in the lower left corner.
  auto isMessage = [](QRgb p) { return qRed(p) > 180 && qGreen(p) > 100 && qBlue(p) < 110; };
  EXPECT_GT(blobOf(img.copy(0, img.height() - 60, 500, 60), isMessage).count, 30);
}

TEST_F(ClothViewTest, MouseDragOrbitsTheCameraAndResetViewRestoresIt) {
  view_.setEquilibrium(solvedEquilibrium({0, 0}));
  render();
  const Eigen::Vector3d start = view_.cameraPose().position;
  testing::dragLeft(&view_, {400, 300}, {520, 300}, 6);
  const ClothView::CameraPose moved = view_.cameraPose();
  // Orbiting turns the camera about its focal point: it moves, but keeps its distance.
  const Eigen::Vector3d focus = moved.focalPoint;
  EXPECT_GT((moved.position - start).norm(), 20.0);
  EXPECT_NEAR((moved.position - focus).norm(), (start - focus).norm(),
              1e-6 * (start - focus).norm());
  view_.resetView();
  EXPECT_LT((view_.cameraPose().position - start).norm(), 1e-6);
}

TEST_F(ClothViewTest, TopViewLooksStraightDownWithYUp) {
  const model::Equilibrium eq = solvedEquilibrium({0, 0});
  view_.setEquilibrium(eq);
  view_.viewFromTop();
  render();
  const ClothView::CameraPose pose = view_.cameraPose();
  const Eigen::Vector3d look = (pose.focalPoint - pose.position).normalized();
  EXPECT_NEAR(look.z(), -1.0, 1e-9);
  EXPECT_NEAR(pose.viewUp.y(), 1.0, 1e-9);
  // Seen from above, +x runs right and +y up the screen.
  const QPointF c = view_.project(eq.xG);
  EXPECT_GT(view_.project(eq.xG + Eigen::Vector3d(10, 0, 0)).x(), c.x() + 5);
  EXPECT_LT(view_.project(eq.xG + Eigen::Vector3d(0, 10, 0)).y(), c.y() - 5);
  // The ball fills the middle (its centre itself shows the lowest-point marker, drawn over it).
  const QImage img = render();
  img.save(QDir::tempPath() + "/ballcloth-widgets/cloth_view_top.png");
  const QPointF off = view_.project(eq.xG + Eigen::Vector3d(15, 0, 0));
  EXPECT_TRUE(isBall(img.pixel(off.toPoint()))) << std::hex << img.pixel(off.toPoint());
  // The side view looks from +x: +y runs right.
  view_.viewFromSide();
  EXPECT_GT(view_.project(eq.xG + Eigen::Vector3d(0, 10, 0)).x(), view_.project(eq.xG).x() + 5);
}

TEST_F(ClothViewTest, ASavedCameraPoseComesBackAndSurvivesTheFirstShape) {
  ClothView::CameraPose saved;
  saved.position = {120, -260, 240};
  saved.focalPoint = {0, 0, -40};
  saved.viewUp = {0, 0, 1};
  view_.setCameraPose(saved);
  view_.setEquilibrium(solvedEquilibrium({0, 0}));  // would frame the camera if none was chosen
  render();
  const ClothView::CameraPose back = view_.cameraPose();
  EXPECT_LT((back.position - saved.position).norm(), 1e-9);
  EXPECT_LT((back.focalPoint - saved.focalPoint).norm(), 1e-9);
  // VTK keeps the view-up orthogonal to the view direction.
  EXPECT_NEAR(back.viewUp.dot(saved.focalPoint - saved.position), 0.0, 1e-9);
  // A degenerate pose is ignored.
  ClothView::CameraPose bad = saved;
  bad.focalPoint = bad.position;
  view_.setCameraPose(bad);
  EXPECT_LT((view_.cameraPose().position - saved.position).norm(), 1e-9);
}

TEST_F(ClothViewTest, ScreenshotWritesAPngOfTheView) {
  view_.setEquilibrium(solvedEquilibrium({0, 0}));
  QTemporaryDir dir;
  const QString path = dir.filePath("view.png");
  ASSERT_TRUE(view_.saveScreenshot(path));
  const QImage png(path);
  ASSERT_FALSE(png.isNull());
  EXPECT_EQ(png.size(), view_.size() * view_.devicePixelRatio());
  EXPECT_TRUE(isBall(png.pixel(view_.project(view_.equilibrium().xG).toPoint())));
  EXPECT_FALSE(view_.saveScreenshot(dir.filePath("no/such/dir/view.png")));
}

}  // namespace
}  // namespace ballcloth::widgets
