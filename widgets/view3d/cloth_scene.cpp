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

namespace ballcloth::widgets {

namespace {

constexpr double kFingertipRadiusMm = 4.0;
constexpr double kFingerLengthMm = 45.0;
// The cloth is drawn this far outside the ball so the two surfaces do not z-fight.
constexpr double kClothClearance = 1.012;

// Points at equal arc-length spacing along a polyline (n >= 2).
std::vector<Eigen::Vector3d> resample(const std::vector<Eigen::Vector3d>& c, int n) {
  std::vector<double> s(c.size(), 0.0);
  for (std::size_t i = 1; i < c.size(); ++i) s[i] = s[i - 1] + (c[i] - c[i - 1]).norm();
  std::vector<Eigen::Vector3d> out;
  out.reserve(n);
  std::size_t seg = 1;
  for (int k = 0; k < n; ++k) {
    const double target = s.back() * k / (n - 1);
    while (seg + 1 < c.size() && s[seg] < target) ++seg;
    const double len = s[seg] - s[seg - 1];
    const double f = len > 0 ? std::clamp((target - s[seg - 1]) / len, 0.0, 1.0) : 0.0;
    out.push_back(c[seg - 1] + f * (c[seg] - c[seg - 1]));
  }
  return out;
}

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

vtkSmartPointer<vtkPolyData> buildClothSurface(const model::Equilibrium& eq, double radiusMm,
                                               int samplesAlong, int samplesAcross) {
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  if (!eq.ok() || samplesAlong < 2 || samplesAcross < 2) return poly;
  for (const auto& c : eq.curves) {
    if (c.size() < 2) return poly;
  }
  std::array<std::vector<Eigen::Vector3d>, 3> curves;
  for (int i = 0; i < 3; ++i) curves[i] = resample(eq.curves[i], samplesAlong);

  auto points = vtkSmartPointer<vtkPoints>::New();
  auto tris = vtkSmartPointer<vtkCellArray>::New();
  const double rMin = radiusMm * kClothClearance;
  for (int i = 0; i < 3; ++i) {
    const auto& ci = curves[i];
    const auto& cj = curves[(i + 1) % 3];
    const vtkIdType base = points->GetNumberOfPoints();
    for (int a = 0; a < samplesAlong; ++a) {
      for (int b = 0; b < samplesAcross; ++b) {
        const double t = static_cast<double>(b) / (samplesAcross - 1);
        Eigen::Vector3d p = (1 - t) * ci[a] + t * cj[a];
        const Eigen::Vector3d d = p - eq.xG;
        if (d.norm() < rMin && d.norm() > 1e-9) p = eq.xG + d.normalized() * rMin;
        points->InsertNextPoint(p.x(), p.y(), p.z());
      }
    }
    auto id = [&](int a, int b) { return base + a * samplesAcross + b; };
    for (int a = 0; a + 1 < samplesAlong; ++a) {
      for (int b = 0; b + 1 < samplesAcross; ++b) {
        if (a > 0) {  // row 0 is the single lowest point: one triangle per quad there
          const vtkIdType t0[3] = {id(a, b), id(a + 1, b), id(a, b + 1)};
          tris->InsertNextCell(3, t0);
        }
        const vtkIdType t1[3] = {id(a, b + 1), id(a + 1, b), id(a + 1, b + 1)};
        tris->InsertNextCell(3, t1);
      }
    }
  }
  poly->SetPoints(points);
  poly->SetPolys(tris);
  return poly;
}

ClothScene::ClothScene()
    : renderer_(vtkSmartPointer<vtkRenderer>::New()),
      overlay_(vtkSmartPointer<vtkRenderer>::New()),
      referencePoly_(vtkSmartPointer<vtkPolyData>::New()),
      measuredPoly_(vtkSmartPointer<vtkPolyData>::New()),
      edgePoly_(vtkSmartPointer<vtkPolyData>::New()),
      message_(vtkSmartPointer<vtkTextActor>::New()) {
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

  const double tipColors[3][3] = {{0.20, 0.80, 0.80}, {0.30, 0.55, 1.00}, {0.75, 0.75, 0.78}};
  const double fingerColor[3] = {0.45, 0.45, 0.50};
  for (int i = 0; i < 3; ++i) {
    auto tip = vtkSmartPointer<vtkSphereSource>::New();
    tip->SetRadius(kFingertipRadiusMm);
    tip->SetThetaResolution(20);
    tip->SetPhiResolution(12);
    fingertips_[i] = makeActor(tip, tipColors[i]);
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

  for (auto* a : {cloth_.GetPointer(), clothEdge_.GetPointer(), ball_.GetPointer(),
                  lowest_.GetPointer(), referenceOrbit_.GetPointer(),
                  measuredOrbit_.GetPointer()}) {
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

void ClothScene::setBallRadius(double radiusMm) {
  if (!(radiusMm > 0) || radiusMm == radiusMm_) return;
  radiusMm_ = radiusMm;
  vtkPolyDataMapper::SafeDownCast(ball_->GetMapper())->SetInputData(markedBall(radiusMm_));
  if (hasShape_) setEquilibrium(eq_);
}

void ClothScene::setEquilibrium(const model::Equilibrium& eq) {
  const double opacity = eq.ok() ? 1.0 : 0.35;
  cloth_->GetProperty()->SetOpacity(opacity);
  ball_->GetProperty()->SetOpacity(opacity);
  if (!eq.ok()) return;  // keep the last good shape, dimmed
  eq_ = eq;
  hasShape_ = true;

  auto surface = buildClothSurface(eq, radiusMm_);
  auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
  normals->SetInputData(surface);
  normals->SplittingOff();
  normals->ConsistencyOn();
  normals->Update();
  vtkPolyDataMapper::SafeDownCast(cloth_->GetMapper())->SetInputData(normals->GetOutput());

  std::vector<Eigen::Vector3d> anchors;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d& x = eq.curves[i].back();
    anchors.push_back(x);
    fingertips_[i]->SetPosition(x.x(), x.y(), x.z());
    fingers_[i]->SetPosition(x.x(), x.y(), x.z());
  }
  edgePoly_->ShallowCopy(polyline(anchors, true));

  lowest_->SetPosition(eq.xG.x(), eq.xG.y(), eq.xG.z() - radiusMm_);
  for (auto* a : {cloth_.GetPointer(), clothEdge_.GetPointer(), ball_.GetPointer(),
                  lowest_.GetPointer()}) {
    a->VisibilityOn();
  }
  for (int i = 0; i < 3; ++i) {
    fingertips_[i]->VisibilityOn();
    fingers_[i]->VisibilityOn();
  }
  updateBallTransform();
  updateOrbits();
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
    m->SetElement(r, 3, eq_.xG[r]);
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
  const Eigen::Vector3d low(eq_.xG.x(), eq_.xG.y(), eq_.xG.z() - radiusMm_);
  std::vector<Eigen::Vector3d> base;
  base.reserve(pts.size());
  for (const auto& X : pts) {
    if (!X.allFinite()) continue;
    const Eigen::Vector2d d = X - eq_.Xc;
    base.emplace_back(low.x() + d.x(), low.y() + d.y(), low.z());
  }
  poly->ShallowCopy(polyline(base, false));
}

void ClothScene::setMessage(const std::string& text) {
  message_->SetInput(text.c_str());
  message_->SetVisibility(!text.empty());
}

void ClothScene::resetCamera(ViewPreset preset) {
  vtkCamera* cam = renderer_->GetActiveCamera();
  const Eigen::Vector3d focus = hasShape_ ? Eigen::Vector3d(0, 0, eq_.xG.z() * 0.5)
                                          : Eigen::Vector3d(0, 0, -20);
  Eigen::Vector3d dir = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  switch (preset) {
    case ViewPreset::kFront: {
      // Steeply above: the ball hangs in the cloth below the fingertips, so a flatter view would
      // show the front panel of the cloth, not the ball.
      const double elev = 62.0 * M_PI / 180.0;
      dir = Eigen::Vector3d(0.0, -std::cos(elev), std::sin(elev));
      break;
    }
    case ViewPreset::kTop:
      dir = Eigen::Vector3d::UnitZ();
      up = Eigen::Vector3d::UnitY();
      break;
    case ViewPreset::kSide: {
      const double elev = 20.0 * M_PI / 180.0;
      dir = Eigen::Vector3d(std::cos(elev), 0.0, std::sin(elev));
      break;
    }
  }
  const Eigen::Vector3d pos = focus + 400.0 * dir;
  cam->SetFocalPoint(focus.x(), focus.y(), focus.z());
  cam->SetPosition(pos.x(), pos.y(), pos.z());
  cam->SetViewUp(up.x(), up.y(), up.z());
  cam->SetViewAngle(30);
  if (hasShape_) {
    renderer_->ResetCamera();
    cam->Dolly(1.35);
  }
  renderer_->ResetCameraClippingRange();
}

Eigen::Vector2d ClothScene::worldToDisplay(const Eigen::Vector3d& xMm) const {
  auto c = vtkSmartPointer<vtkCoordinate>::New();
  c->SetCoordinateSystemToWorld();
  c->SetValue(xMm.x(), xMm.y(), xMm.z());
  const double* d = c->GetComputedDoubleDisplayValue(renderer_);
  return {d[0], d[1]};
}

}  // namespace ballcloth::widgets
