// The orbit learning loop (docs/model.md section 12.3): the law of orbit_learning_law.h on the
// commanded path of learned_path_schedule.h. It bins the error Xcr - Xc^ of every row by its phase
// in the period, Xc^ the estimate it learns from (FeedbackOptions::learnFrom: the fused one unless
// asked); each completed cycle turns the bins into the next correction.
//
// At construction the law is checked against the plant the planner believes (checkConvergence()):
// a gain that would not converge there is lowered, and the loop is refused (std::invalid_argument
// with the check's message) when no usable gain converges. Q learns the mean unless the estimate
// is the gyro's.
#pragma once

#include <memory>

#include "device/run/feedback_loop.h"
#include "device/run/learned_path_schedule.h"
#include "device/run/orbit_learning_law.h"

namespace ballcloth::device {

class OrbitLearningLoop final : public FeedbackLoop {
 public:
  static constexpr int kBinsPerCycleOfF = 64;

  // reference: the orbit with its f; periodS: its period (q / f for a Lissajous kappa = p / q).
  // plant: the servo lag the planner believes and the input's lead (ResolvedPlan::lagS,
  // inputAdvanceS); the learning filter leads by options.learnLagS, else by plant.lagS.
  OrbitLearningLoop(const model::Orbit& reference, double periodS, const model::LinearMap& map,
                    const FeedbackOptions& options, double zLimitMm, const BelievedPlant& plant);

  PlanInput input() const override;
  Eigen::Vector2d referenceAt(double tS) const override { return schedule_->referenceAt(tS); }
  Eigen::Vector2d commandAt(double tS) const override { return schedule_->commandAt(tS); }
  CyclePosition positionAt(double tS) const override { return schedule_->positionAt(tS); }
  void add(const BenchRow& row) override;
  void cycleCompleted(const CycleFigure& cycle) override;
  SessionController status() const override;

  // What the convergence check found at start (the gain it runs, the bound, why it lowered it).
  const ConvergenceCheck& convergence() const { return convergence_; }
  ContactEstimate learnsFrom() const { return learnFrom_; }

 private:
  std::shared_ptr<LearnedPathSchedule> schedule_;
  ConvergenceCheck convergence_;
  OrbitLearningLaw law_;
  ContactEstimate learnFrom_;
  double fHz_;
  long binnedCycle_ = -1;
  PathCorrection errorSum_;
  Eigen::VectorXi counts_;
  LearningDecision decision_;
};

}  // namespace ballcloth::device
