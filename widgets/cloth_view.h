// The 3-D view of the bench: a ClothScene (cloth, ball, fingertips, lowest point, orbits) hosted in
// a VtkHost. It shows whatever it is given: the live hand, the slider model or a replay; it computes
// no model itself.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <QString>
#include <memory>
#include <vector>

#include "model/equilibrium.h"
#include "widgets/vtk_host.h"

namespace ballcloth::widgets {

class ClothScene;

class ClothView : public VtkHost {
  Q_OBJECT

 public:
  explicit ClothView(QWidget* parent = nullptr);
  ~ClothView() override;

  // Ball radius in mm (model::Params::R); the equilibrium does not carry it.
  void setBallRadius(double radiusMm);
  // Redraws the cloth, ball and fingertips. A failed equilibrium keeps the last good shape, dimmed,
  // and shows "No equilibrium: <reason>".
  void setEquilibrium(const model::Equilibrium& eq);
  // Orientation of the ball's body frame in the base frame.
  void setBallOrientation(const Eigen::Quaterniond& q);
  // Reference Xcr and measured Xce contact points in cloth coordinates, mm, oldest first.
  void setReferenceOrbit(const std::vector<Eigen::Vector2d>& clothPointsMm);
  void setMeasuredOrbit(const std::vector<Eigen::Vector2d>& clothPointsMm);

  // Pixel position in the widget (origin top-left, logical pixels) of a base-frame point, for tests.
  QPointF project(const Eigen::Vector3d& xMm) const;
  const ClothScene& scene() const { return *scene_; }

 public slots:
  void resetView();
  // Renders the view and saves it as PNG. Returns false (and leaves no file) when it cannot write.
  bool saveScreenshot(const QString& path);

 private:
  std::unique_ptr<ClothScene> scene_;
};

}  // namespace ballcloth::widgets
