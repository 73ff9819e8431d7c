#include "widgets/view3d/cloth_view.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <QImage>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "widgets/common/model_text.h"
#include "widgets/view3d/cloth_scene.h"

namespace ballcloth::widgets {

ClothView::ClothView(QWidget* parent)
    : VtkThreadHost(parent), scene_(adoptScene(std::make_unique<ClothScene>())) {
  setToolTip(tr("Left drag: orbit. Middle or Shift+left drag: pan. Wheel or right drag: zoom."));
}

ClothView::~ClothView() = default;

void ClothView::setBallRadius(double radiusMm) {
  post([scene = scene_, radiusMm] { scene->setBallRadius(radiusMm); }, "radius");
}

void ClothView::setEquilibrium(const model::Equilibrium& eq) {
  if (eq.ok()) {
    eq_ = eq;
    hasShape_ = true;
  }
  const std::string message =
      eq.ok() ? std::string()
              : tr("No equilibrium: %1").arg(ModelText::noEquilibrium(eq)).toStdString();
  // The newest change replaces one still waiting. A failed one may replace the good shape it is to
  // keep, so it carries that shape along (failures are rare; good shapes cost one rebuild).
  std::optional<model::Equilibrium> lastGood;
  if (!eq.ok() && hasShape_) lastGood = eq_;
  post(
      [scene = scene_, eq, lastGood, message] {
        if (lastGood) scene->setEquilibrium(*lastGood);
        scene->setEquilibrium(eq);
        scene->setMessage(message);
      },
      "equilibrium");
}

void ClothView::setSimulatedCloth(const device::ClothMesh& mesh, const device::PlantTruth& truth) {
  if (mesh.nodesMm.empty() || !truth.hasPose) return;
  SimulatedCloth c;
  c.nodesMm = mesh.nodesMm;
  c.triangles = mesh.triangles;
  c.corners = mesh.corners;
  c.ballCentreMm = truth.xGMm;
  c.ballQ = truth.Q;
  c.contactXcMm = truth.XcMm;
  const std::string caption =
      tr("Physics bench: the simulation's own cloth and ball (a model, not data)").toStdString();
  // The same key as a new equilibrium: whichever shape came last is the one drawn.
  post([scene = scene_, c = std::move(c), caption] { scene->setSimulatedCloth(c, caption); },
       "equilibrium");
}

void ClothView::setBallOrientation(const Eigen::Quaterniond& q) {
  post([scene = scene_, q] { scene->setBallOrientation(q); }, "orientation");
}

void ClothView::setReferenceOrbit(const std::vector<Eigen::Vector2d>& clothPointsMm) {
  post([scene = scene_, clothPointsMm] { scene->setReferenceOrbit(clothPointsMm); }, "reference");
}

void ClothView::setMeasuredOrbit(const std::vector<Eigen::Vector2d>& clothPointsMm) {
  post([scene = scene_, clothPointsMm] { scene->setMeasuredOrbit(clothPointsMm); }, "measured");
}

QPointF ClothView::project(const Eigen::Vector3d& xMm) {
  return project(std::vector<Eigen::Vector3d>{xMm}).front();
}

std::vector<QPointF> ClothView::project(const std::vector<Eigen::Vector3d>& xMm) {
  const double heightPx = renderSize().height();
  const auto d = runSync([scene = scene_, xMm] {
    std::vector<Eigen::Vector2d> display;
    display.reserve(xMm.size());
    for (const Eigen::Vector3d& x : xMm) display.push_back(scene->worldToDisplay(x));
    return display;
  });
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<QPointF> widget(xMm.size(), QPointF(nan, nan));
  if (!d) return widget;
  const qreal px = devicePixelRatioF() * renderScale();
  for (std::size_t i = 0; i < d->size(); ++i) {
    widget[i] = QPointF((*d)[i].x() / px, (heightPx - (*d)[i].y()) / px);
  }
  return widget;
}

ClothView::CameraPose ClothView::cameraPose() {
  return runSync([scene = scene_] { return scene->cameraPose(); }).value_or(CameraPose{});
}

void ClothView::setCameraPose(const CameraPose& pose) {
  if ((pose.position - pose.focalPoint).norm() < 1e-9 || !pose.position.allFinite() ||
      !pose.focalPoint.allFinite() || !(pose.viewUp.norm() > 0)) {
    return;
  }
  // Moving the camera off the preset's pose also tells the scene to stop framing the preset.
  post(
      [scene = scene_, pose] {
        vtkCamera* cam = scene->renderer()->GetActiveCamera();
        cam->SetPosition(pose.position.data());
        cam->SetFocalPoint(pose.focalPoint.data());
        cam->SetViewUp(pose.viewUp.data());
        cam->OrthogonalizeViewUp();
        scene->renderer()->ResetCameraClippingRange();
      },
      "camera");
}

void ClothView::resetView() { viewFromFront(); }

void ClothView::viewFromFront() {
  post([scene = scene_] { scene->resetCamera(ClothScene::ViewPreset::kFront); }, "camera");
}

void ClothView::viewFromTop() {
  post([scene = scene_] { scene->resetCamera(ClothScene::ViewPreset::kTop); }, "camera");
}

void ClothView::viewFromSide() {
  post([scene = scene_] { scene->resetCamera(ClothScene::ViewPreset::kSide); }, "camera");
}

bool ClothView::saveScreenshot(const QString& path) {
  const QImage image = grabFramebuffer();
  return !image.isNull() && image.save(path, "PNG");
}

void ClothView::resizeEvent(QResizeEvent* event) {
  VtkThreadHost::resizeEvent(event);  // posts the new size first
  post([scene = scene_] { scene->keepPresetFramed(); }, "reframe");
}

}  // namespace ballcloth::widgets
