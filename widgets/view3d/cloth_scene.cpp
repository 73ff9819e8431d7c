#include "widgets/view3d/cloth_scene.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCoordinate.h>
#include <vtkLineSource.h>
#include <vtkMatrix4x4.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "widgets/view3d/cloth_surface.h"

namespace ballcloth::widgets {

namespace {

constexpr double kFingerLengthMm = 45.0;
// The camera of each preset before there is a shape to frame.
constexpr double kNoShapeDistanceMm = 400.0;

vtkSmartPointer<vtkActor> makeActor(vtkPolyData* poly, const double rgb[3]) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
  return actor;
}

vtkSmartPointer<vtkActor> makeActor(vtkAlgorithm* source, const double rgb[3]) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(source->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
  return actor;
}

vtkSmartPointer<vtkPolyData> polyline(const std::vector<Eigen::Vector3d>& pts, bool closed) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  for (const auto& p : pts) points->InsertNextPoint(p.x(), p.y(), p.z());
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  if (pts.size() >= 2) {
    lines->InsertNextCell(static_cast<vtkIdType>(pts.size() + (closed ? 1 : 0)));
    for (std::size_t i = 0; i < pts.size(); ++i) lines->InsertCellPoint(static_cast<vtkIdType>(i));
    if (closed) lines->InsertCellPoint(0);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetLines(lines);
  return poly;
}

// A tube along the polyline in poly; later ShallowCopy()s into poly move the tube.
vtkSmartPointer<vtkActor> makeTubeActor(vtkPolyData* poly, double radiusMm, const double rgb[3]) {
  auto tube = vtkSmartPointer<vtkTubeFilter>::New();
  tube->SetInputData(poly);
  tube->SetRadius(radiusMm);
  tube->SetNumberOfSides(8);
  tube->CappingOn();
  return makeActor(tube, rgb);
}

// Unit sphere coloured by octant of the body frame (cell colours, so the band edges stay sharp):
// the sign pattern of (x, y, z) makes every rotation of the ball visible.
vtkSmartPointer<vtkPolyData> markedBall(double radiusMm) {
  auto sphere = vtkSmartPointer<vtkSphereSource>::New();
  sphere->SetRadius(radiusMm);
  // Multiples of 4 and 2 put cell edges on the x = 0, y = 0 and z = 0 planes.
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(32);
  sphere->Update();
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->DeepCopy(sphere->GetOutput());
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetNumberOfComponents(3);
  colors->SetName("octant");
  auto ids = vtkSmartPointer<vtkIdList>::New();
  for (vtkIdType c = 0; c < poly->GetNumberOfCells(); ++c) {
    poly->GetCellPoints(c, ids);
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
      double p[3];
      poly->GetPoint(ids->GetId(k), p);
      centre += Eigen::Vector3d(p[0], p[1], p[2]);
    }
    const bool a = (centre.x() >= 0) == (centre.y() >= 0) ? centre.z() >= 0 : centre.z() < 0;
    const double* rgb = a ? SceneColors::kBallA : SceneColors::kBallB;
    colors->InsertNextTuple3(rgb[0] * 255, rgb[1] * 255, rgb[2] * 255);
  }
  poly->GetCellData()->SetScalars(colors);
  return poly;
}

}  // namespace

ClothScene::ClothScene()
    : renderer_(vtkSmartPointer<vtkRenderer>::New()),
      overlay_(vtkSmartPointer<vtkRenderer>::New()),
      referencePoly_(vtkSmartPointer<vtkPolyData>::New()),
      measuredPoly_(vtkSmartPointer<vtkPolyData>::New()),
      edgePoly_(vtkSmartPointer<vtkPolyData>::New()),
      message_(vtkSmartPointer<vtkTextActor>::New()),
      caption_(vtkSmartPointer<vtkTextActor>::New()) {
  renderer_->GradientBackgroundOn();
  renderer_->SetBackground(SceneColors::kBackgroundBottom[0], SceneColors::kBackgroundBottom[1],
                           SceneColors::kBackgroundBottom[2]);
  renderer_->SetBackground2(SceneColors::kBackgroundTop[0], SceneColors::kBackgroundTop[1],
                            SceneColors::kBackgroundTop[2]);
  renderer_->TwoSidedLightingOn();
  // The overlay shares the camera and is drawn after the main layer with a cleared depth buffer:
  // the orbits and the lowest point lie under the ball and would otherwise never be visible.
  overlay_->SetLayer(1);
  overlay_->SetActiveCamera(renderer_->GetActiveCamera());
  overlay_->InteractiveOff();

  cloth_ = makeActor(vtkSmartPointer<vtkPolyData>::New().GetPointer(), SceneColors::kCloth);
  cloth_->GetProperty()->SetSpecular(0.15);
  cloth_->GetProperty()->SetInterpolationToGouraud();
  renderer_->AddActor(cloth_);

  const double edge[3] = {0.35, 0.42, 0.55};
  clothEdge_ = makeTubeActor(edgePoly_, 0.9, edge);
  renderer_->AddActor(clothEdge_);

  ball_ = makeActor(markedBall(radiusMm_), SceneColors::kBallA);
  ball_->GetProperty()->SetSpecular(0.3);
  ball_->GetProperty()->SetSpecularPower(30);
  renderer_->AddActor(ball_);

  const double fingerColor[3] = {0.45, 0.45, 0.50};
  for (int i = 0; i < 3; ++i) {
    auto tip = vtkSmartPointer<vtkSphereSource>::New();
    tip->SetRadius(kFingertipRadiusMm);
    tip->SetThetaResolution(20);
    tip->SetPhiResolution(12);
    fingertips_[i] = makeActor(tip, SceneColors::kFingertips[i]);
    renderer_->AddActor(fingertips_[i]);
    auto finger = vtkSmartPointer<vtkLineSource>::New();
    finger->SetPoint1(0, 0, 0);
    finger->SetPoint2(0, 0, kFingerLengthMm);
    auto tube = vtkSmartPointer<vtkTubeFilter>::New();
    tube->SetInputConnection(finger->GetOutputPort());
    tube->SetRadius(kFingertipRadiusMm * 0.6);
    tube->SetNumberOfSides(16);
    tube->CappingOn();
    fingers_[i] = makeActor(tube, fingerColor);
    renderer_->AddActor(fingers_[i]);
  }

  auto low = vtkSmartPointer<vtkSphereSource>::New();
  low->SetRadius(1.8);
  lowest_ = makeActor(low, SceneColors::kLowestPoint);
  overlay_->AddActor(lowest_);
  referenceOrbit_ = makeTubeActor(referencePoly_, 0.45, SceneColors::kReferenceOrbit);
  measuredOrbit_ = makeTubeActor(measuredPoly_, 0.45, SceneColors::kMeasuredOrbit);
  overlay_->AddActor(referenceOrbit_);
  overlay_->AddActor(measuredOrbit_);

  message_->GetTextProperty()->SetFontSize(18);
  message_->GetTextProperty()->SetColor(1.0, 0.62, 0.25);
  message_->SetDisplayPosition(12, 12);
  message_->VisibilityOff();
  renderer_->AddActor2D(message_);
  caption_->GetTextProperty()->SetFontSize(14);
  caption_->GetTextProperty()->SetColor(0.80, 0.84, 0.90);
  caption_->GetTextProperty()->SetJustificationToRight();
  caption_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  caption_->GetPositionCoordinate()->SetValue(0.985, 0.02);
  caption_->VisibilityOff();
  renderer_->AddActor2D(caption_);

  for (auto* a :
       {cloth_.GetPointer(), clothEdge_.GetPointer(), ball_.GetPointer(), lowest_.GetPointer(),
        referenceOrbit_.GetPointer(), measuredOrbit_.GetPointer()}) {
    a->VisibilityOff();
  }
  for (int i = 0; i < 3; ++i) {
    fingertips_[i]->VisibilityOff();
    fingers_[i]->VisibilityOff();
  }
  resetCamera();
}

ClothScene::~ClothScene() = default;

vtkRenderer* ClothScene::renderer() const { return renderer_; }
vtkRenderer* ClothScene::overlayRenderer() const { return overlay_; }

std::vector<vtkRenderer*> ClothScene::renderers() const { return {renderer_, overlay_}; }

void ClothScene::setBallRadius(double radiusMm) {
  if (!(radiusMm > 0) || radiusMm == radiusMm_) return;
  radiusMm_ = radiusMm;
  vtkPolyDataMapper::SafeDownCast(ball_->GetMapper())->SetInputData(markedBall(radiusMm_));
  if (hasShape_ && !simulated_) setEquilibrium(eq_);
}

void ClothScene::setEquilibrium(const model::Equilibrium& eq) {
  const double opacity = eq.ok() ? 1.0 : 0.35;
  cloth_->GetProperty()->SetOpacity(opacity);
  ball_->GetProperty()->SetOpacity(opacity);
  if (!eq.ok()) return;  // keep the last good shape, dimmed
  eq_ = eq;
  hasShape_ = true;
  simulated_ = false;
  caption_->VisibilityOff();
  ballCentre_ = eq.xG;
  contactXc_ = eq.Xc;

  auto surface = buildClothSurface(eq, radiusMm_);
  showClothSurface(surface);

  placeShape({eq.curves[0].back(), eq.curves[1].back(), eq.curves[2].back()});
}

void ClothScene::showClothSurface(vtkPolyData* surface) {
  auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
  normals->SetInputData(surface);
  normals->SplittingOff();
  normals->ConsistencyOn();
  normals->Update();
  vtkPolyDataMapper::SafeDownCast(cloth_->GetMapper())->SetInputData(normals->GetOutput());
}

void ClothScene::setSimulatedCloth(const SimulatedCloth& c, const std::string& caption) {
  const auto nodes = static_cast<int>(c.nodesMm.size());
  if (nodes == 0 || c.triangles.empty()) return;
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetNumberOfPoints(nodes);
  for (int i = 0; i < nodes; ++i) {
    const Eigen::Vector3f& x = c.nodesMm[static_cast<std::size_t>(i)];
    points->SetPoint(i, x.x(), x.y(), x.z());
  }
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  for (const auto& t : c.triangles) {
    if (std::min({t[0], t[1], t[2]}) < 0 || std::max({t[0], t[1], t[2]}) >= nodes) continue;
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    cells->InsertNextCell(3, ids);
  }
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(points);
  surface->SetPolys(cells);
  showClothSurface(surface);
  cloth_->GetProperty()->SetOpacity(1.0);
  ball_->GetProperty()->SetOpacity(1.0);

  hasShape_ = true;
  simulated_ = true;
  ballCentre_ = c.ballCentreMm;
  contactXc_ = c.contactXcMm;
  orientation_ = c.ballQ.normalized();
  caption_->SetInput(caption.c_str());
  caption_->SetVisibility(!caption.empty());
  std::array<Eigen::Vector3d, 3> anchors;
  for (int i = 0; i < 3; ++i) {
    const int n = std::clamp(c.corners[static_cast<std::size_t>(i)], 0, nodes - 1);
    anchors[static_cast<std::size_t>(i)] = c.nodesMm[static_cast<std::size_t>(n)].cast<double>();
  }
  placeShape(anchors);
}

void ClothScene::placeShape(const std::array<Eigen::Vector3d, 3>& anchorPoints) {
  anchors_ = anchorPoints;
  std::vector<Eigen::Vector3d> anchors(anchorPoints.begin(), anchorPoints.end());
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d& x = anchors[static_cast<std::size_t>(i)];
    fingertips_[i]->SetPosition(x.x(), x.y(), x.z());
    fingers_[i]->SetPosition(x.x(), x.y(), x.z());
  }
  edgePoly_->ShallowCopy(polyline(anchors, true));

  lowest_->SetPosition(ballCentre_.x(), ballCentre_.y(), ballCentre_.z() - radiusMm_);
  for (auto* a :
       {cloth_.GetPointer(), clothEdge_.GetPointer(), ball_.GetPointer(), lowest_.GetPointer()}) {
    a->VisibilityOn();
  }
  for (int i = 0; i < 3; ++i) {
    fingertips_[i]->VisibilityOn();
    fingers_[i]->VisibilityOn();
  }
  updateBallTransform();
  updateOrbits();
  keepPresetFramed();
}

void ClothScene::setBallOrientation(const Eigen::Quaterniond& q) {
  orientation_ = q.normalized();
  updateBallTransform();
}

void ClothScene::updateBallTransform() {
  const Eigen::Matrix3d rot = orientation_.toRotationMatrix();
  auto m = vtkSmartPointer<vtkMatrix4x4>::New();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m->SetElement(r, c, rot(r, c));
    m->SetElement(r, 3, ballCentre_[r]);
  }
  ball_->SetUserMatrix(m);
}

void ClothScene::setReferenceOrbit(const std::vector<Eigen::Vector2d>& clothPointsMm) {
  referencePts_ = clothPointsMm;
  updateOrbit(referencePoly_, referencePts_);
  referenceOrbit_->SetVisibility(hasShape_ && referencePts_.size() >= 2);
}

void ClothScene::setMeasuredOrbit(const std::vector<Eigen::Vector2d>& clothPointsMm) {
  measuredPts_ = clothPointsMm;
  updateOrbit(measuredPoly_, measuredPts_);
  measuredOrbit_->SetVisibility(hasShape_ && measuredPts_.size() >= 2);
}

void ClothScene::updateOrbits() {
  setReferenceOrbit(referencePts_);
  setMeasuredOrbit(measuredPts_);
}

void ClothScene::updateOrbit(vtkPolyData* poly, const std::vector<Eigen::Vector2d>& pts) {
  const Eigen::Vector3d low(ballCentre_.x(), ballCentre_.y(), ballCentre_.z() - radiusMm_);
  std::vector<Eigen::Vector3d> base;
  base.reserve(pts.size());
  for (const auto& X : pts) {
    if (!X.allFinite()) continue;
    const Eigen::Vector2d d = X - contactXc_;
    base.emplace_back(low.x() + d.x(), low.y() + d.y(), low.z());
  }
  poly->ShallowCopy(polyline(base, false));
}

void ClothScene::setMessage(const std::string& text) {
  message_->SetInput(text.c_str());
  message_->SetVisibility(!text.empty());
}

void ClothScene::resetCamera(ViewPreset preset) {
  preset_ = preset;
  seen_ = {};  // shapes seen under another preset do not widen this one
  framePreset();
}

void ClothScene::keepPresetFramed() {
  if (!preset_) return;
  const CameraPose now = cameraPose();
  const double tol = 1e-9 * std::max(1.0, (now.position - now.focalPoint).norm());
  if ((now.position - framedPose_.position).norm() > tol ||
      (now.focalPoint - framedPose_.focalPoint).norm() > tol ||
      (now.viewUp - framedPose_.viewUp).norm() > 1e-9) {
    preset_.reset();  // moved by the mouse or to a saved pose: the user's camera now
    return;
  }
  if (!hasShape_) return;
  seeCurrentShape();
  if (!framedShape_ || viewAspect() != framedAspect_ ||
      viewFill(framedPose_, seenSpheres(), kViewAngleDeg, framedAspect_) > 1 - kFrameMargin / 2) {
    framePreset();
  }
}

void ClothScene::framePreset() {
  Eigen::Vector3d towards = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  switch (*preset_) {
    case ViewPreset::kFront: {
      // Steeply above: the ball hangs in the cloth below the fingertips, so a flatter view would
      // show the front panel of the cloth, not the ball.
      const double elev = 62.0 * M_PI / 180.0;
      towards = Eigen::Vector3d(0.0, -std::cos(elev), std::sin(elev));
      break;
    }
    case ViewPreset::kTop:
      up = Eigen::Vector3d::UnitY();
      break;
    case ViewPreset::kSide: {
      const double elev = 20.0 * M_PI / 180.0;
      towards = Eigen::Vector3d(std::cos(elev), 0.0, std::sin(elev));
      break;
    }
  }
  const double aspect = viewAspect();
  CameraPose pose;
  if (hasShape_) {
    seeCurrentShape();
    FramingView view;
    view.towardsCamera = towards;
    view.viewUp = up;
    view.viewAngleDeg = kViewAngleDeg;
    view.aspect = aspect;
    view.margin = kFrameMargin;
    try {
      pose = frameSpheres(seenSpheres(), view);
    } catch (const std::invalid_argument&) {
      return;  // a shape that is not finite: keep the camera rather than end the render thread
    }
  } else {
    pose.focalPoint = Eigen::Vector3d(0, 0, -20);
    pose.position = pose.focalPoint + kNoShapeDistanceMm * towards;
    pose.viewUp = up;
  }
  vtkCamera* cam = renderer_->GetActiveCamera();
  cam->SetViewAngle(kViewAngleDeg);
  cam->SetFocalPoint(pose.focalPoint.data());
  cam->SetPosition(pose.position.data());
  cam->SetViewUp(pose.viewUp.data());
  cam->OrthogonalizeViewUp();
  renderer_->ResetCameraClippingRange();
  framedPose_ = cameraPose();  // as VTK holds it, so keepPresetFramed() compares like with like
  framedAspect_ = aspect;
  framedShape_ = hasShape_;
}

void ClothScene::seeCurrentShape() {
  seen_[0].extend(ballCentre_);
  for (int i = 0; i < 3; ++i) seen_[i + 1].extend(anchors_[static_cast<std::size_t>(i)]);
}

std::vector<ViewSphere> ClothScene::seenSpheres() const {
  // The corners of each box of centres: the frustum is convex, so framing them frames every
  // sphere in between. The cloth lies in the convex hull of the ball and the fingertips (it wraps
  // the ball kClothClearance out and runs straight to the anchors).
  std::vector<ViewSphere> spheres;
  for (std::size_t k = 0; k < seen_.size(); ++k) {
    if (seen_[k].isEmpty()) continue;
    const double r = k == 0 ? radiusMm_ * kClothClearance : kFingertipRadiusMm;
    for (int c = 0; c < 8; ++c) {
      spheres.push_back({seen_[k].corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)), r});
    }
  }
  return spheres;
}

double ClothScene::viewAspect() const {
  // The renderer's size in its window; 1 before it has a window (a scene rendered nowhere yet).
  const int* size = renderer_->GetVTKWindow() != nullptr ? renderer_->GetSize() : nullptr;
  return size != nullptr && size[0] > 0 && size[1] > 0 ? static_cast<double>(size[0]) / size[1]
                                                       : 1.0;
}

CameraPose ClothScene::cameraPose() const {
  vtkCamera* cam = renderer_->GetActiveCamera();
  CameraPose pose;
  pose.position = Eigen::Vector3d(cam->GetPosition());
  pose.focalPoint = Eigen::Vector3d(cam->GetFocalPoint());
  pose.viewUp = Eigen::Vector3d(cam->GetViewUp());
  return pose;
}

Eigen::Vector2d ClothScene::worldToDisplay(const Eigen::Vector3d& xMm) const {
  auto c = vtkSmartPointer<vtkCoordinate>::New();
  c->SetCoordinateSystemToWorld();
  c->SetValue(xMm.x(), xMm.y(), xMm.z());
  const double* d = c->GetComputedDoubleDisplayValue(renderer_);
  return {d[0], d[1]};
}

}  // namespace ballcloth::widgets
