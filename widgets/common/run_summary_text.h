// The figures a run ends with, worded for the operator: what `ballcloth-cli run --json` reports
// (device/recording/session_manifest.h, SessionSummary) for the run just finished or the session
// being replayed, through tr() and with the default QLocale's numbers (ModelText::number), so a
// translated UI shows the same figures in its own language. The feedback loop's state is worded
// from its data (kind, C, f, efficiency, gain, correction, saturated), not from the loop's English
// message (docs/model.md section 12).
#pragma once

#include <QCoreApplication>
#include <QString>

#include "device/recording/session_manifest.h"
#include "device/run/run_plan.h"

namespace ballcloth::widgets {

class RunSummaryText {
  Q_DECLARE_TR_FUNCTIONS(ballcloth::widgets::RunSummaryText)

 public:
  // One line per figure: cycles, the final spin rate (against the target of a spin plan), the
  // final tracking error, for a feedback run the loop's final state, and on a simulated plant the
  // same figures by its truth.
  static QString describe(const device::SessionSummary& summary, const device::RunPlan& plan);
  // The final spin rate against the target, e.g. "9.8 °/s, 2 % below the target of 10 °/s".
  static QString spinAgainstTarget(double finalDegPerS, double targetDegPerS);
  // How the run went for the simulated plant's true ball (SessionTruthSummary), said to be a
  // simulation's; only a simulated plant has it.
  static QString truth(const device::SessionTruthSummary& t, double targetDegPerS);
  // The feedback loop's final state; empty for an open-loop run.
  static QString controller(const device::SessionController& c);
};

}  // namespace ballcloth::widgets
