// The 3-D view of the bench: a ClothScene (cloth, ball, fingertips, lowest point, orbits) rendered
// by a VtkThreadHost on its own thread. It shows whatever it is given: the live hand, the slider
// model or a replay; it computes no model itself. The setters only hand copies to the render thread
// (the newest of each kind wins), so they cost the UI thread microseconds at any sample rate.
// The scene is owned by the host and only named here, so includers get neither VTK nor threads.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <QPointF>
#include <QString>
#include <vector>

#include "device/hand/plant_truth.h"
#include "model/equilibrium.h"
#include "widgets/view3d/camera_pose.h"
#include "widgets/view3d/vtk_thread_host.h"

namespace ballcloth::widgets {

class ClothScene;

class ClothView : public VtkThreadHost {
  Q_OBJECT

 public:
  using CameraPose = widgets::CameraPose;

  explicit ClothView(QWidget* parent = nullptr);
  ~ClothView() override;

  // Ball radius in mm (model::Params::R); the equilibrium does not carry it.
  void setBallRadius(double radiusMm);
  // Redraws the cloth, ball and fingertips. A failed equilibrium keeps the last good shape, dimmed,
  // and shows "No equilibrium: <reason>".
  void setEquilibrium(const model::Equilibrium& eq);
  // A simulated plant's own cloth and the ball's true pose (plant_truth.h), drawn as they are in
  // place of the model's shape until the next setEquilibrium(); the view says that it shows a
  // simulation's truth. corners: the mesh nodes the fingertips carry.
  void setSimulatedCloth(const device::ClothMesh& mesh, const device::PlantTruth& truth);
  // Orientation of the ball's body frame in the base frame.
  void setBallOrientation(const Eigen::Quaterniond& q);
  // Reference Xcr and measured Xce contact points in cloth coordinates, mm, oldest first.
  void setReferenceOrbit(const std::vector<Eigen::Vector2d>& clothPointsMm);
  void setMeasuredOrbit(const std::vector<Eigen::Vector2d>& clothPointsMm);

  // The solved equilibrium whose shape is on screen (a failed one keeps the last good shape), and
  // whether there is one yet.
  const model::Equilibrium& equilibrium() const { return eq_; }
  bool hasEquilibrium() const { return hasShape_; }

  // The camera of the newest frame, base frame, mm; waits for the render thread. If that does not
  // answer (stopped, or stuck past the answer timeout) the result is the default pose, whose
  // position equals its focal point, which setCameraPose ignores.
  CameraPose cameraPose();
  // Puts the camera there (a saved view), also over the framing of the first shape. A pose that
  // is not finite or has position == focal point is ignored.
  void setCameraPose(const CameraPose& pose);

  // Pixel position in the widget (origin top-left, logical pixels) of a base-frame point, with the
  // camera of the newest frame; waits for the render thread (for tests and overlays, not per
  // frame). NaN if the render thread does not answer.
  QPointF project(const Eigen::Vector3d& xMm);
  // The same for many points in one wait (each wait costs the render thread a frame).
  std::vector<QPointF> project(const std::vector<Eigen::Vector3d>& xMm);

 public slots:
  void resetView();
  // The camera presets of ClothScene::ViewPreset, each framing the whole hand.
  void viewFromFront();
  void viewFromTop();
  void viewFromSide();
  // Renders the view and saves it as PNG. Returns false (and leaves no file) when it cannot write.
  bool saveScreenshot(const QString& path);

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  // Owned by the host; touched only inside posted functions, which capture this pointer, never
  // `this`: the host may still run them after the ClothView part is destroyed.
  ClothScene* const scene_;
  model::Equilibrium eq_;
  bool hasShape_ = false;
};

}  // namespace ballcloth::widgets
