// The QOpenGLWidget host renders the same scene as ClothView: the ball's colour is where the camera
// projects xG, the image fills the widget at any render scale, and a mouse drag orbits the camera.
#include "widgets/view3d/vtk_host.h"

#include <gtest/gtest.h>

#include <QTest>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "scene_support.h"
#include "widgets/view3d/cloth_scene.h"

namespace ballcloth::widgets {
namespace {

bool isBall(QRgb c) { return qRed(c) > 90 && qRed(c) > 1.6 * qBlue(c) + 20; }

class VtkHostTest : public ::testing::Test {
 protected:
  void SetUp() override {
    host_.addRenderer(scene_.renderer());
    host_.addRenderer(scene_.overlayRenderer());
    host_.resize(640, 480);
    host_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&host_));
    eq_ = testing::solvedEquilibrium({0, 0});
    scene_.setEquilibrium(eq_);
    scene_.resetCamera();
  }

  // Widget coordinates of a base-frame point, from VTK's display coordinates (origin bottom-left,
  // in render pixels).
  QPointF project(const Eigen::Vector3d& x) const {
    const Eigen::Vector2d d = scene_.worldToDisplay(x);
    const double px = host_.devicePixelRatioF() * host_.renderScale();
    return {d.x() / px, host_.renderSize().height() / px - d.y() / px};
  }

  ClothScene scene_;
  VtkHost host_;
  model::Equilibrium eq_;
};

TEST_F(VtkHostTest, BallIsWhereTheCameraProjectsItsCentre) {
  const QImage img = host_.grabFramebuffer().convertToFormat(QImage::Format_RGB32);
  ASSERT_EQ(img.size(), host_.size() * host_.devicePixelRatio());
  EXPECT_TRUE(isBall(img.pixel(project(eq_.xG).toPoint())));
  EXPECT_FALSE(isBall(img.pixel(5, 5)));  // background
  EXPECT_GE(host_.lastFrameMs(), 0.0);
}

TEST_F(VtkHostTest, HalfRenderScaleStillFillsTheWidget) {
  host_.setRenderScale(0.5);
  EXPECT_EQ(host_.renderSize(), host_.size() * host_.devicePixelRatio() / 2);
  const QImage img = host_.grabFramebuffer().convertToFormat(QImage::Format_RGB32);
  ASSERT_EQ(img.size(), host_.size() * host_.devicePixelRatio());
  const QPointF c = project(eq_.xG);
  EXPECT_TRUE(isBall(img.pixel(c.toPoint())));
}

TEST_F(VtkHostTest, MouseDragOrbitsTheCamera) {
  host_.grabFramebuffer();
  vtkCamera* cam = scene_.renderer()->GetActiveCamera();
  const Eigen::Vector3d start(cam->GetPosition());
  const Eigen::Vector3d focus(cam->GetFocalPoint());
  testing::dragLeft(&host_, {320, 240}, {320, 330}, 1);
  const Eigen::Vector3d moved(cam->GetPosition());
  EXPECT_GT((moved - start).norm(), 20.0);
  EXPECT_NEAR((moved - focus).norm(), (start - focus).norm(), 1e-6 * (start - focus).norm());
}

}  // namespace
}  // namespace ballcloth::widgets
