// The VTK scene of the bench (docs/model.md sections 1, 2 and 5): the cloth surface through the
// three model curves, the ball with rotation markings, the fingertips, the lowest point and the
// reference and measured orbits. Pure VTK: no Qt here, so the scene can be rendered by any render
// window (the threaded ClothView, an offscreen window in a test).
#pragma once

#include <vtkSmartPointer.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "model/equilibrium.h"
#include "widgets/view3d/camera_framing.h"
#include "widgets/view3d/camera_pose.h"
#include "widgets/view3d/render_scene.h"

class vtkActor;
class vtkPolyData;
class vtkRenderer;
class vtkTextActor;

namespace ballcloth::widgets {

// A simulated plant's own cloth and ball at one instant (the physics bench's lattice, the ball's
// true pose): drawn as they are, in place of the model's cloth. Base frame, mm.
struct SimulatedCloth {
  std::vector<Eigen::Vector3f> nodesMm;
  std::vector<std::array<int, 3>> triangles;
  std::array<int, 3> corners{0, 0, 0};  // the nodes the fingertips 1, 2, 3 carry
  Eigen::Vector3d ballCentreMm{0, 0, 0};
  Eigen::Quaterniond ballQ = Eigen::Quaterniond::Identity();
  Eigen::Vector2d contactXcMm{0, 0};  // the cloth point under the ball, flat-cloth frame
};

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
  // Fingertips 1, 2 (the moving ones) and 3.
  static constexpr double kFingertips[3][3] = {
      {0.20, 0.80, 0.80}, {0.30, 0.55, 1.00}, {0.75, 0.75, 0.78}};
};

class ClothScene : public RenderScene {
 public:
  static constexpr double kFingertipRadiusMm = 4.0;
  static constexpr double kViewAngleDeg = 30.0;  // vertical field of view
  // Free image at each side of a preset framing, as a fraction of the half-width and half-height.
  static constexpr double kFrameMargin = 0.12;

  ClothScene();
  ~ClothScene() override;
  ClothScene(const ClothScene&) = delete;
  ClothScene& operator=(const ClothScene&) = delete;

  vtkRenderer* renderer() const;         // the main layer: cloth, ball, fingertips
  vtkRenderer* overlayRenderer() const;  // layer 1, drawn over the ball: orbits, lowest point
  std::vector<vtkRenderer*> renderers() const override;

  void setBallRadius(double radiusMm);
  double ballRadius() const { return radiusMm_; }

  // Rebuilds the cloth and moves ball and fingertips. When eq is not ok the last good shape stays
  // on screen, dimmed, under the message given by setMessage (the caller translates it).
  void setEquilibrium(const model::Equilibrium& eq);
  const model::Equilibrium& equilibrium() const { return eq_; }
  bool hasEquilibrium() const { return hasShape_; }
  // Draws a simulated plant's cloth and ball as they are (SimulatedCloth) instead of the model's
  // shape, until the next setEquilibrium(); the caption says what is shown. An empty mesh changes
  // nothing.
  void setSimulatedCloth(const SimulatedCloth& cloth, const std::string& caption);
  bool showsSimulatedCloth() const { return simulated_; }
  // Orientation of the ball body frame in the base frame (rotates the markings).
  void setBallOrientation(const Eigen::Quaterniond& q);
  // Orbits as contact points in cloth coordinates (mm). They are drawn on the contact patch, which
  // the model takes as flat and horizontal at the lowest point: cloth point X sits at
  // x_low + (X - Xc, 0) in the base frame.
  void setReferenceOrbit(const std::vector<Eigen::Vector2d>& clothPointsMm);
  void setMeasuredOrbit(const std::vector<Eigen::Vector2d>& clothPointsMm);
  // A line of text over the view (status, "no equilibrium: ..."); empty hides it.
  void setMessage(const std::string& text);

  // Camera presets, each framing the whole hand (the three fingertips, the ball and the cloth,
  // which lies in their convex hull) with kFrameMargin free at every side, for the view's aspect.
  // kFront looks from the front (the two moving fingers face -y) and steeply above, kTop straight
  // down (x right, y up, as the XY plot), kSide from +x and a little above.
  enum class ViewPreset { kFront, kTop, kSide };
  void resetCamera(ViewPreset preset = ViewPreset::kFront);
  // Keeps a preset framed while nobody has moved the camera since: after the render window's
  // aspect changed it frames again, and when a shape reaches into the margin it frames every shape
  // seen since the preset was chosen, so the frame settles after one cycle of a motion instead of
  // following it. New shapes call it themselves; the host calls it after a resize. Once the camera
  // has been moved (mouse, a saved pose), it leaves the camera alone until the next preset.
  void keepPresetFramed();
  // The camera now, base frame, mm.
  CameraPose cameraPose() const;
  // Display coordinates (pixels, origin bottom-left) of a base-frame point; needs the renderer in a
  // window of known size.
  Eigen::Vector2d worldToDisplay(const Eigen::Vector3d& xMm) const;

 private:
  void showClothSurface(vtkPolyData* surface);  // with smoothed normals
  void placeShape(const std::array<Eigen::Vector3d, 3>& anchors);
  void updateOrbit(vtkPolyData* poly, const std::vector<Eigen::Vector2d>& pts);
  void updateOrbits();
  void updateBallTransform();
  void framePreset();
  void seeCurrentShape();
  std::vector<ViewSphere> seenSpheres() const;
  double viewAspect() const;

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
  vtkSmartPointer<vtkTextActor> caption_;

  model::Equilibrium eq_;
  bool hasShape_ = false;
  // What the ball and the orbits are placed by: the equilibrium's, or the simulated cloth's.
  bool simulated_ = false;
  Eigen::Vector3d ballCentre_{0, 0, 0};
  Eigen::Vector2d contactXc_{0, 0};
  std::array<Eigen::Vector3d, 3> anchors_{};
  double radiusMm_ = 30.0;
  Eigen::Quaterniond orientation_ = Eigen::Quaterniond::Identity();
  std::vector<Eigen::Vector2d> referencePts_;
  std::vector<Eigen::Vector2d> measuredPts_;

  // Preset framing: which preset holds the camera (none once it was moved), the pose it set, for
  // what aspect and shape, and the ball and fingertip centres seen since it was chosen.
  std::optional<ViewPreset> preset_;
  CameraPose framedPose_;
  double framedAspect_ = 0.0;
  bool framedShape_ = false;
  std::array<Eigen::AlignedBox3d, 4> seen_;  // ball, fingertips 1..3
};

}  // namespace ballcloth::widgets
