#include "widgets/view3d/cloth_view.h"

#include <QImage>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "widgets/view3d/cloth_scene.h"
#include "widgets/common/model_text.h"

namespace ballcloth::widgets {

ClothView::ClothView(QWidget* parent) : VtkThreadHost(parent), scene_(std::make_unique<ClothScene>()) {
  addRenderer(scene_->renderer());
  addRenderer(scene_->overlayRenderer());
  setToolTip(tr("Left drag: orbit. Middle or Shift+left drag: pan. Wheel or right drag: zoom."));
}

ClothView::~ClothView() {
  // The scene's VTK objects belong to the render thread until it has stopped.
  stopRendering();
}

void ClothView::setBallRadius(double radiusMm) {
  post([this, radiusMm] { scene_->setBallRadius(radiusMm); }, "radius");
}

void ClothView::setEquilibrium(const model::Equilibrium& eq) {
  const bool first = !hasShape_ && eq.ok() && !cameraChosen_;
  if (eq.ok()) {
    eq_ = eq;
    hasShape_ = true;
  }
  const std::string message =
      eq.ok() ? std::string()
              : tr("No equilibrium: %1").arg(ModelText::noEquilibrium(eq)).toStdString();
  // The first solved shape also frames the camera, so it must not be merged away.
  post(
      [this, eq, message, first] {
        scene_->setEquilibrium(eq);
        scene_->setMessage(message);
        if (first) scene_->resetCamera();
      },
      first ? std::string() : std::string("equilibrium"));
}

void ClothView::setBallOrientation(const Eigen::Quaterniond& q) {
  post([this, q] { scene_->setBallOrientation(q); }, "orientation");
}

void ClothView::setReferenceOrbit(const std::vector<Eigen::Vector2d>& clothPointsMm) {
  post([this, clothPointsMm] { scene_->setReferenceOrbit(clothPointsMm); }, "reference");
}

void ClothView::setMeasuredOrbit(const std::vector<Eigen::Vector2d>& clothPointsMm) {
  post([this, clothPointsMm] { scene_->setMeasuredOrbit(clothPointsMm); }, "measured");
}

QPointF ClothView::project(const Eigen::Vector3d& xMm) {
  Eigen::Vector2d d = Eigen::Vector2d::Zero();
  const double heightPx = renderSize().height();
  runSync([&] { d = scene_->worldToDisplay(xMm); });
  const qreal px = devicePixelRatioF() * renderScale();
  return {d.x() / px, (heightPx - d.y()) / px};
}

ClothView::CameraPose ClothView::cameraPose() {
  CameraPose pose;
  runSync([&] {
    vtkCamera* cam = scene_->renderer()->GetActiveCamera();
    pose.position = Eigen::Vector3d(cam->GetPosition());
    pose.focalPoint = Eigen::Vector3d(cam->GetFocalPoint());
    pose.viewUp = Eigen::Vector3d(cam->GetViewUp());
  });
  return pose;
}

void ClothView::setCameraPose(const CameraPose& pose) {
  if ((pose.position - pose.focalPoint).norm() < 1e-9 || !pose.position.allFinite() ||
      !pose.focalPoint.allFinite() || !(pose.viewUp.norm() > 0)) {
    return;
  }
  cameraChosen_ = true;
  post(
      [this, pose] {
        vtkCamera* cam = scene_->renderer()->GetActiveCamera();
        cam->SetPosition(pose.position.data());
        cam->SetFocalPoint(pose.focalPoint.data());
        cam->SetViewUp(pose.viewUp.data());
        cam->OrthogonalizeViewUp();
        scene_->renderer()->ResetCameraClippingRange();
      },
      "camera");
}

void ClothView::resetView() { viewFromFront(); }

void ClothView::viewFromFront() {
  post([this] { scene_->resetCamera(ClothScene::ViewPreset::kFront); }, "camera");
}

void ClothView::viewFromTop() {
  post([this] { scene_->resetCamera(ClothScene::ViewPreset::kTop); }, "camera");
}

void ClothView::viewFromSide() {
  post([this] { scene_->resetCamera(ClothScene::ViewPreset::kSide); }, "camera");
}

bool ClothView::saveScreenshot(const QString& path) {
  const QImage image = grabFramebuffer();
  return !image.isNull() && image.save(path, "PNG");
}

}  // namespace ballcloth::widgets
