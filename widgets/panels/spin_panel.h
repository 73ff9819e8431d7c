// Spin mode: the operator asks for a spin rate about the vertical and a contact frequency f; the
// panel shows the circle-based plan of docs/model.md section 6 (C, the finger amplitude P and
// phases, the predicted angle per cycle, the axis tilt), warns when P exceeds the travel and offers
// the lowest f that fits. Planning is closed-form, so it runs on every edit. With "Exact inverse"
// checked the input is also planned through the exact inverse of the equilibrium map
// (model/exact_input_plan.h, ~10-25 ms at N = 256) on a background thread, latest request wins
// (LatestJob): the panel shows the exact input's peaks and how far the linear input would miss the
// circle, and runPlan() asks for the exact inverse.
//
// With an identified model in use (setIdentifiedModel()) the figures are those of the plan the run
// will execute: device::compensatedPlan() on the identified map, as device::resolvePlan() plans it
// (device/run/run_plan.h, docs/model.md section 11), so the circle, P, the warnings, the travel
// check and the lowest f that fits are the run's, and a plan shown as fitting is not refused at
// Start for its travel. The panel then says so, with k, the spin efficiency, the rate the circle
// is planned for and the input's lead.
#pragma once

#include <QWidget>
#include <memory>
#include <optional>

#include "device/recording/session_manifest.h"
#include "device/run/identified_model.h"
#include "device/run/run_plan.h"
#include "model/exact_input_plan.h"
#include "model/linear_map.h"
#include "model/params.h"
#include "model/spin_plan.h"
#include "widgets/common/latest_job.h"

class QCheckBox;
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
  // The whole geometry, for the exact inverse (its R replaces the one of setLinearMap).
  void setParams(const model::Params& p);
  // The hand's fingertip speed limit (device::SafetyConfig::maxSpeedMmPerS), 0 for none.
  void setSpeedLimitMmPerS(double v);
  // The identified model the next runs plan with (RunLauncher::setIdentifiedModel()); empty: the
  // fitted map of setLinearMap(). The fitted map is still awaited before anything is planned,
  // as a run waits for it.
  void setIdentifiedModel(const std::optional<device::IdentifiedModel>& model);
  const std::optional<device::IdentifiedModel>& identifiedModel() const { return identified_; }
  // What the panel says of the identified model's compensation; empty without one.
  QString identifiedModelText() const;

  bool exactInverse() const;
  void setExactInverse(bool on);
  // Spin-rate feedback for the next run (device/run/spin_rate_loop.h): off by default.
  bool closedLoop() const;
  void setClosedLoop(bool on);
  // What the running loop reports (C, f, estimated efficiency, saturated); nothing: no loop runs.
  void showLoopStatus(const std::optional<device::SessionController>& status);
  QString loopStatusText() const;
  // The exact plan for the current request, once computed (empty while planning, when unchecked).
  const std::optional<model::ExactPlan>& exactPlan() const { return exact_; }
  bool exactPlanning() const { return exactJob_->busy(); }
  // What a run of this panel's spin is: the target rate, f and the inverse chosen.
  device::RunPlan runPlan() const;

  void setTarget(double omegaDegPerS, double fHz);
  // The plan the run will execute: with an identified model, its request is the compensated one
  // (plan().request.omegaDegPerS is the rate the circle is planned for, runPlan() the target).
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
  // What the exact inverse is computed from: a copy, for the worker thread.
  struct ExactRequest {
    model::Orbit orbit;
    model::LinearMap map;
    model::Params params;
    double zLimitMm = 0.0;
  };

  // The request planned: request_, or its compensation with the identified model.
  model::SpinRequest plannedRequest() const;
  void replan();
  void planExact();
  void showPlan();
  QString exactRows() const;
  void retranslate();

  QDoubleSpinBox* omega_ = nullptr;
  QDoubleSpinBox* f_ = nullptr;
  QLabel* omegaLabel_ = nullptr;
  QLabel* fLabel_ = nullptr;
  QLabel* result_ = nullptr;
  QLabel* warning_ = nullptr;
  QLabel* identifiedNote_ = nullptr;
  QPushButton* useFMin_ = nullptr;
  QCheckBox* exactBox_ = nullptr;
  QCheckBox* closedLoopBox_ = nullptr;
  QLabel* loopStatus_ = nullptr;
  std::optional<device::SessionController> loopStatusData_;

  // What the operator asks for on the fitted map: the target rate, f, k, B, R, the limits.
  model::SpinRequest request_;
  std::optional<device::IdentifiedModel> identified_;
  model::SpinPlan plan_;
  model::Params params_;
  std::optional<model::ExactPlan> exact_;
  // After the state its result updates, so it dies (and drops a late result) first.
  std::unique_ptr<LatestJob<ExactRequest, model::ExactPlan>> exactJob_;
};

}  // namespace ballcloth::widgets
