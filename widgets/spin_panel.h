// Spin mode: the operator asks for a spin rate about the vertical and a contact frequency f; the
// panel shows the circle-based plan of docs/model.md section 6 (C, the finger amplitude P and
// phases, the predicted angle per cycle, the axis tilt), warns when P exceeds the travel and offers
// the lowest f that fits. Planning is closed-form, so it runs on every edit.
#pragma once

#include <QWidget>

#include "model/linear_map.h"
#include "model/spin_plan.h"

class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace ballcloth::widgets {

class SpinPanel : public QWidget {
  Q_OBJECT

 public:
  explicit SpinPanel(QWidget* parent = nullptr);

  // The fitted map for the current geometry (k and B) and the ball radius; until a map with k > 0
  // is set the panel says that it waits for the fit.
  void setLinearMap(const model::LinearMap& map, double RMm);
  void setTravelMm(double zLimitMm);

  void setTarget(double omegaDegPerS, double fHz);
  const model::SpinPlan& plan() const { return plan_; }

  // Raises f to the lowest value (at the spin box's resolution) at which P fits; false when no f
  // in range does.
  bool useLowestFittingF();
  QPushButton* useSuggestedFButton() const { return useFMin_; }

 signals:
  void planChanged(const ballcloth::model::SpinPlan& plan);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void replan();
  void showPlan();
  void retranslate();

  QDoubleSpinBox* omega_ = nullptr;
  QDoubleSpinBox* f_ = nullptr;
  QLabel* omegaLabel_ = nullptr;
  QLabel* fLabel_ = nullptr;
  QLabel* result_ = nullptr;
  QLabel* warning_ = nullptr;
  QPushButton* useFMin_ = nullptr;

  model::SpinRequest request_;
  model::SpinPlan plan_;
};

}  // namespace ballcloth::widgets
