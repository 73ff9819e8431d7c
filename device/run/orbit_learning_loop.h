// The orbit learning loop (docs/model.md section 12.3): the law of orbit_learning_law.h on the
// commanded path of learned_path_schedule.h. It bins the error Xcr - Xce of every row by its phase
// in the period; each completed cycle turns the bins into the next correction.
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
  OrbitLearningLoop(const model::Orbit& reference, double periodS, const model::LinearMap& map,
                    const FeedbackOptions& options, double zLimitMm);

  PlanInput input() const override;
  Eigen::Vector2d referenceAt(double tS) const override { return schedule_->referenceAt(tS); }
  Eigen::Vector2d commandAt(double tS) const override { return schedule_->commandAt(tS); }
  CyclePosition positionAt(double tS) const override { return schedule_->positionAt(tS); }
  void add(const BenchRow& row) override;
  void cycleCompleted(const CycleFigure& cycle) override;
  SessionController status() const override;

 private:
  std::shared_ptr<LearnedPathSchedule> schedule_;
  OrbitLearningLaw law_;
  double fHz_;
  long binnedCycle_ = -1;
  PathCorrection errorSum_;
  Eigen::VectorXi counts_;
  LearningDecision decision_;
};

}  // namespace ballcloth::device
