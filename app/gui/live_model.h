// Turns the hand's rows into what the views show: plot rows (widgets::PlotSample), the ball's
// orientation and the orbit tails for the 3-D view, and the equilibrium at the measured fingertip
// heights. The interpretation (docs/model.md section 5) lives here rather than in the main window:
//
//   Q from the gyro (OrientationEstimator, exact per-sample integration, no tilt gain, as the run
//   evaluator does). Spin rate: the rate of the twist of Q about the vertical (2 atan2(q_z, q_w),
//   unwrapped) over the last spinWindowS: rolling round the circle spins the ball by the geometric
//   phase of section 6 while omega_z stays near zero, so omega_z itself would not show the spin.
//   Euler angles from Q (roll, pitch, yaw, ZYX);
//   Xce: the row's own dead-reckoned estimate in runs and replays, else our DeadReckoner.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <deque>
#include <optional>
#include <span>
#include <vector>

#include "device/recording/session_row.h"
#include "model/dead_reckoning.h"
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
  Eigen::Quaterniond orientation() const;
  // Equilibrium at the last measured fingertip heights (warm-started, ~20 us).
  const model::Equilibrium& equilibrium();

  const std::vector<Eigen::Vector2d>& referenceTail() const { return referenceTail_; }
  const std::vector<Eigen::Vector2d>& measuredTail() const { return measuredTail_; }

 private:
  void pushTail(double tS, const Eigen::Vector2d& Xcr, const Eigen::Vector2d& Xce, bool hasReference);

  model::Params params_;
  model::EquilibriumSolver solver_;
  std::optional<model::DeadReckoner> reckoner_;
  std::optional<double> spinTargetDegPerS_;
  double tailS_ = 3.0;
  double spinWindowS_ = 1.0;
  double twistDeg_ = 0.0;  // unwrapped twist of Q about the vertical
  std::deque<std::pair<double, double>> twistTimes_;
  bool hasSample_ = false;
  device::Sample last_;
  double lastTS_ = 0.0;
  bool equilibriumStale_ = true;
  model::Equilibrium eq_;
  std::optional<model::Equilibrium> lastOk_;
  std::deque<std::pair<double, Eigen::Vector2d>> refTimes_, measTimes_;
  std::vector<Eigen::Vector2d> referenceTail_, measuredTail_;
};

}  // namespace ballcloth::gui
