#include "widgets/cloth_view.h"

#include <QImage>
#include <vtkGenericOpenGLRenderWindow.h>

#include "widgets/cloth_scene.h"

namespace ballcloth::widgets {

ClothView::ClothView(QWidget* parent) : VtkHost(parent), scene_(std::make_unique<ClothScene>()) {
  addRenderer(scene_->renderer());
  addRenderer(scene_->overlayRenderer());
  setToolTip(tr("Left drag: orbit. Middle or Shift+left drag: pan. Wheel or right drag: zoom."));
}

ClothView::~ClothView() = default;

void ClothView::setBallRadius(double radiusMm) {
  scene_->setBallRadius(radiusMm);
  update();
}

void ClothView::setEquilibrium(const model::Equilibrium& eq) {
  const bool first = !scene_->hasEquilibrium();
  scene_->setEquilibrium(eq);
  scene_->setMessage(eq.ok() ? std::string()
                             : tr("No equilibrium: %1")
                                   .arg(QString::fromStdString(eq.reason))
                                   .toStdString());
  if (first && scene_->hasEquilibrium()) scene_->resetCamera();
  update();
}

void ClothView::setBallOrientation(const Eigen::Quaterniond& q) {
  scene_->setBallOrientation(q);
  update();
}

void ClothView::setReferenceOrbit(const std::vector<Eigen::Vector2d>& clothPointsMm) {
  scene_->setReferenceOrbit(clothPointsMm);
  update();
}

void ClothView::setMeasuredOrbit(const std::vector<Eigen::Vector2d>& clothPointsMm) {
  scene_->setMeasuredOrbit(clothPointsMm);
  update();
}

QPointF ClothView::project(const Eigen::Vector3d& xMm) const {
  const Eigen::Vector2d d = scene_->worldToDisplay(xMm);
  const qreal px = devicePixelRatioF() * renderScale();
  return {d.x() / px, (renderWindow()->GetSize()[1] - d.y()) / px};
}

void ClothView::resetView() {
  scene_->resetCamera();
  update();
}

bool ClothView::saveScreenshot(const QString& path) {
  const QImage image = grabFramebuffer();
  return !image.isNull() && image.save(path, "PNG");
}

}  // namespace ballcloth::widgets
