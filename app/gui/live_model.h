// Turns the hand's rows into what the views show: plot rows (widgets::PlotSample), the ball's
// orientation and the orbit tails for the 3-D view, and the equilibrium at the measured fingertip
// heights. The interpretation (docs/model.md section 5) lives here rather than in the main window:
//
//   Q and Xce: one estimator per stream of rows, device::BallEstimator with its start rule (Q from
//   the IMU's own angles at the first sample).
//     - A live run: the rows carry the run's Q and Xce (SessionRow::orientation, from the
//       RunEvaluator inside RunController), and they are shown as they are. This class's own
//       estimator stays idle (reset), so there is one estimator during a run, the run's.
//     - A replay: the recorded rows carry Xce but no Q. The first row's Xce starts this class's
//       estimator on the recorded gyro, so Q here is the recording's Q to the bit (the replay's
//       end shows the summary's net rotation).
//     - No run (manual driving, a connected hand at rest): nothing else estimates the ball, so this
//       class's estimator does, started at the model's contact point for the measured heights.
//       After a run it starts afresh on the next rows (the IMU's own angles), not from the run's
//       last Q.
//   The three contact estimates (docs/model.md section 5.7): the rows' own, or this class's
//   estimator's where the rows have none (manual mode, a replay of a session recorded before
//   them); the slip indicator from the shown gyro and kinematic estimates' paths over the last
//   spinWindowS; the measured orbit tail is the fused estimate's. Spin rate: the rate of the twist
//   of Q about the vertical (2 atan2(q_z, q_w), unwrapped) over the last spinWindowS: rolling round
//   the circle spins the ball by the geometric phase of section 6 while omega_z stays near zero, so
//   omega_z itself would not show the spin. Roll, pitch, yaw as the IMU reports them
//   (model::rollPitchYawFromQuaternion).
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
  // The orientation shown: the run's (rows that carry one), else this class's estimate.
  const Eigen::Quaterniond& orientation() const { return orientation_; }
  // This class's own estimator: in a replay and without a run; idle (not started) while the rows
  // carry the run's estimate.
  const device::BallEstimator& estimate() const { return estimate_; }
  // Whether the last row came with the run's estimate.
  bool followsRun() const { return followsRun_; }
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
  void addSlip(widgets::PlotSample& p);

  model::Params params_;
  model::EquilibriumSolver solver_;
  device::BallEstimator estimate_;
  bool estimateHasReference_ = false;  // the estimate started on rows of a run or a replay
  bool followsRun_ = false;
  Eigen::Quaterniond orientation_ = Eigen::Quaterniond::Identity();
  std::optional<double> spinTargetDegPerS_;
  double tailS_ = 3.0;
  double spinWindowS_ = 1.0;
  double twistDeg_ = 0.0;  // unwrapped twist of Q about the vertical
  std::deque<std::pair<double, double>> twistTimes_;
  struct SlipStep {
    double tS;
    double gyroMm;
    double kinematicMm;
  };
  std::deque<SlipStep> slipSteps_;  // the paths' steps over the last spinWindowS
  double gyroPathMm_ = 0.0;
  double kinematicPathMm_ = 0.0;
  std::optional<Eigen::Vector2d> lastXce_;
  std::optional<Eigen::Vector2d> lastXck_;
  bool hasSample_ = false;
  device::Sample last_;
  bool equilibriumStale_ = true;
  model::Equilibrium eq_;
  std::optional<model::Equilibrium> lastOk_;
  std::deque<std::pair<double, Eigen::Vector2d>> refTimes_, measTimes_;
  std::vector<Eigen::Vector2d> referenceTail_, measuredTail_;
};

}  // namespace ballcloth::gui
