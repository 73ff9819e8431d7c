// Turns the hand's rows into what the views show: plot rows (widgets::PlotSample), the ball's
// orientation and the orbit tails for the 3-D view, and the equilibrium at the measured fingertip
// heights. The interpretation (docs/model.md section 5) lives here rather than in the main window:
//
//   Q and Xce: device::BallEstimator, the estimator the run's evaluator uses, with its start rule
//   (Q from the IMU's own angles at the first sample). Rows of a run or a replay carry the run's
//   Xce: its first one starts our estimate, so Q here is the run's Q to the bit, and the rows' own
//   Xce is shown. Without a reference (manual mode) the estimate starts at the model's contact
//   point for the measured heights. Spin rate: the rate of the twist of Q about the vertical (2
//   atan2(q_z, q_w), unwrapped) over the last spinWindowS: rolling round the circle spins the ball
//   by the geometric phase of section 6 while omega_z stays near zero, so omega_z itself would not
//   show the spin. Roll, pitch, yaw as the IMU reports them (model::rollPitchYawFromQuaternion).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <deque>
#include <optional>
#include <span>
#include <vector>

#include "device/recording/session_row.h"
#include "device/run/ball_estimator.h"
#include "model/equilibrium.h"
#include "model/equilibrium_solver.h"
#include "model/params.h"
#include "widgets/plots/plot_sample.h"

namespace ballcloth::gui {

class LiveModel {
 public:
  explicit LiveModel(const model::Params& p = {});

  void setParams(const model::Params& p);
  // Forget the history: a new run, a replay seek, a new hand.
  void reset();
  // The spin target shown against the measured rate; empty for none.
  void setSpinTarget(std::optional<double> degPerS) { spinTargetDegPerS_ = degPerS; }
  void setTailSeconds(double s) { tailS_ = s; }
  // Window of the spin rate; one period of the contact circle (1/f) averages out its wobble.
  void setSpinWindowSeconds(double s) { spinWindowS_ = s; }

  // hasReference: the rows carry Xcr and Xce (run or replay).
  std::vector<widgets::PlotSample> add(std::span<const device::SessionRow> rows, bool hasReference);

  bool hasSample() const { return hasSample_; }
  const device::Sample& lastSample() const { return last_; }
  const Eigen::Quaterniond& orientation() const { return estimate_.orientation(); }
  // The estimate behind the views (what the run's evaluator computes from the same rows).
  const device::BallEstimator& estimate() const { return estimate_; }
  // Equilibrium at the last measured fingertip heights (warm-started, ~20 us).
  const model::Equilibrium& equilibrium();

  const std::vector<Eigen::Vector2d>& referenceTail() const { return referenceTail_; }
  const std::vector<Eigen::Vector2d>& measuredTail() const { return measuredTail_; }

 private:
  void pushTail(double tS, const Eigen::Vector2d& Xcr, const Eigen::Vector2d& Xce,
                bool hasReference);
  // Where the estimate starts for a first row: the run's own Xce, else the model's contact point.
  Eigen::Vector2d startContact(const device::SessionRow& row, bool hasReference);
  void addSpin(widgets::PlotSample& p);

  model::Params params_;
  model::EquilibriumSolver solver_;
  device::BallEstimator estimate_;
  bool estimateHasReference_ = false;  // the estimate started on rows of a run or a replay
  std::optional<double> spinTargetDegPerS_;
  double tailS_ = 3.0;
  double spinWindowS_ = 1.0;
  double twistDeg_ = 0.0;  // unwrapped twist of Q about the vertical
  std::deque<std::pair<double, double>> twistTimes_;
  bool hasSample_ = false;
  device::Sample last_;
  bool equilibriumStale_ = true;
  model::Equilibrium eq_;
  std::optional<model::Equilibrium> lastOk_;
  std::deque<std::pair<double, Eigen::Vector2d>> refTimes_, measTimes_;
  std::vector<Eigen::Vector2d> referenceTail_, measuredTail_;
};

}  // namespace ballcloth::gui
