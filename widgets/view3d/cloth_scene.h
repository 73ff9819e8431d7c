// The VTK scene of the bench (docs/model.md sections 1, 2 and 5): the cloth surface through the three
// model curves, the ball with rotation markings, the fingertips, the lowest point and the reference
// and measured orbits. Pure VTK: no Qt here, so the scene can be rendered by any render window
// (the Qt-hosted ClothView, an offscreen window in a bench program).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>
#include <vtkSmartPointer.h>

#include "model/equilibrium.h"

class vtkActor;
class vtkCamera;
class vtkPolyData;
class vtkRenderer;
class vtkTextActor;

namespace ballcloth::widgets {

// Colours of the scene, RGB in 0..1. Public so tests can tell the ball from the cloth in pixels.
struct SceneColors {
  static constexpr double kBallA[3] = {0.86, 0.16, 0.10};  // octants, alternating
  static constexpr double kBallB[3] = {0.96, 0.78, 0.10};
  static constexpr double kCloth[3] = {0.55, 0.68, 0.86};
  static constexpr double kReferenceOrbit[3] = {0.10, 0.75, 0.30};
  static constexpr double kMeasuredOrbit[3] = {0.95, 0.30, 0.85};
  static constexpr double kLowestPoint[3] = {1.0, 1.0, 1.0};
  static constexpr double kBackgroundTop[3] = {0.16, 0.18, 0.22};
  static constexpr double kBackgroundBottom[3] = {0.05, 0.06, 0.08};
};

// Builds the triangulated cloth of an equilibrium. Each model curve i (lowest point -> arc -> anchor
// i) is resampled by arc length to the same number of points; between neighbouring curves i and j
// the surface is the ruled fan P(s, t) = (1 - t) C_i(s) + t C_j(s), which reaches the lowest point at
// s = 0 and the cloth edge between anchors i and j at s = 1. Interpolated points that fall inside
// the ball are pushed out to its surface, so the cloth wraps the ball instead of cutting through it.
// Returns an empty polydata when eq is not ok.
vtkSmartPointer<vtkPolyData> buildClothSurface(const model::Equilibrium& eq, double radiusMm,
                                               int samplesAlong = 48, int samplesAcross = 16);

class ClothScene {
 public:
  ClothScene();
  ~ClothScene();
  ClothScene(const ClothScene&) = delete;
  ClothScene& operator=(const ClothScene&) = delete;

  vtkRenderer* renderer() const;         // the main layer: cloth, ball, fingertips
  vtkRenderer* overlayRenderer() const;  // layer 1, drawn over the ball: orbits, lowest point

  void setBallRadius(double radiusMm);
  double ballRadius() const { return radiusMm_; }

  // Rebuilds the cloth and moves ball and fingertips. When eq is not ok the last good shape stays
  // on screen, dimmed, under the message given by setMessage (the caller translates it).
  void setEquilibrium(const model::Equilibrium& eq);
  const model::Equilibrium& equilibrium() const { return eq_; }
  bool hasEquilibrium() const { return hasShape_; }
  // Orientation of the ball body frame in the base frame (rotates the markings).
  void setBallOrientation(const Eigen::Quaterniond& q);
  // Orbits as contact points in cloth coordinates (mm). They are drawn on the contact patch, which
  // the model takes as flat and horizontal at the lowest point: cloth point X sits at
  // x_low + (X - Xc, 0) in the base frame.
  void setReferenceOrbit(const std::vector<Eigen::Vector2d>& clothPointsMm);
  void setMeasuredOrbit(const std::vector<Eigen::Vector2d>& clothPointsMm);
  // A line of text over the view (status, "no equilibrium: ..."); empty hides it.
  void setMessage(const std::string& text);

  // Camera presets, each framing the whole hand: kFront looks from the front (the two moving
  // fingers face -y) and steeply above, kTop straight down (x right, y up, as the XY plot),
  // kSide from +x and a little above.
  enum class ViewPreset { kFront, kTop, kSide };
  void resetCamera(ViewPreset preset = ViewPreset::kFront);
  // Display coordinates (pixels, origin bottom-left) of a base-frame point; needs the renderer in a
  // window of known size.
  Eigen::Vector2d worldToDisplay(const Eigen::Vector3d& xMm) const;

 private:
  void updateOrbit(vtkPolyData* poly, const std::vector<Eigen::Vector2d>& pts);
  void updateOrbits();
  void updateBallTransform();

  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkRenderer> overlay_;
  vtkSmartPointer<vtkActor> cloth_;
  vtkSmartPointer<vtkActor> clothEdge_;
  vtkSmartPointer<vtkActor> ball_;
  vtkSmartPointer<vtkActor> lowest_;
  vtkSmartPointer<vtkActor> fingertips_[3];
  vtkSmartPointer<vtkActor> fingers_[3];
  vtkSmartPointer<vtkActor> referenceOrbit_;
  vtkSmartPointer<vtkActor> measuredOrbit_;
  vtkSmartPointer<vtkPolyData> referencePoly_;
  vtkSmartPointer<vtkPolyData> measuredPoly_;
  vtkSmartPointer<vtkPolyData> edgePoly_;
  vtkSmartPointer<vtkTextActor> message_;

  model::Equilibrium eq_;
  bool hasShape_ = false;
  double radiusMm_ = 30.0;
  Eigen::Quaterniond orientation_ = Eigen::Quaterniond::Identity();
  std::vector<Eigen::Vector2d> referencePts_;
  std::vector<Eigen::Vector2d> measuredPts_;
};

}  // namespace ballcloth::widgets
