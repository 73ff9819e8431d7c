#include "widgets/common/run_summary_text.h"

#include <QStringList>
#include <cmath>

#include "widgets/common/model_text.h"

namespace ballcloth::widgets {

QString RunSummaryText::spinAgainstTarget(double finalDegPerS, double targetDegPerS) {
  const QString rate = ModelText::number(std::round(finalDegPerS * 10.0) / 10.0);
  const QString target = ModelText::number(targetDegPerS);
  if (!(std::abs(targetDegPerS) > 0.0)) return tr("%1 °/s").arg(rate);
  const double offPercent = std::round((finalDegPerS / targetDegPerS - 1.0) * 1000.0) / 10.0;
  if (offPercent == 0.0) return tr("%1 °/s, on the target of %2 °/s").arg(rate, target);
  const QString off = ModelText::number(std::abs(offPercent));
  return offPercent < 0.0 ? tr("%1 °/s, %2 % below the target of %3 °/s").arg(rate, off, target)
                          : tr("%1 °/s, %2 % above the target of %3 °/s").arg(rate, off, target);
}

QString RunSummaryText::controller(const device::SessionController& c) {
  const QString f = ModelText::number(std::round(c.fHz * 100.0) / 100.0);
  if (c.kind == "spin_rate") {
    const QString loop = tr("Closed loop: C = %1 mm, f = %2 Hz, estimated spin efficiency %3")
                             .arg(ModelText::mm(c.CMm), f,
                                  ModelText::number(std::round(c.efficiency * 100.0) / 100.0));
    QString state;
    if (c.belowNoiseFloor) {
      state =
          tr("below the noise floor: the gyro resolves a spin from %1 °/s in a cycle (its noise "
             "%2 °/s), more than the target, so the circle was held")
              .arg(ModelText::number(c.noiseFloorDegPerS), ModelText::number(c.gyroNoiseDps));
    } else if (c.updates == 0) {
      state = tr("no whole cycle to adjust from");
    } else if (c.saturated) {
      state = tr("saturated by the finger travel or speed limit at C = %1 mm, f = %2 Hz")
                  .arg(ModelText::mm(c.CMm), f);
    } else {
      state = tr("on target after %1 adjustments").arg(c.updates);
    }
    if (c.skipped > 0) {
      state += QStringLiteral("\n") +
               tr("%1 cycles not counted (ramps, within the gyro's noise or the wrong way)")
                   .arg(c.skipped);
    }
    return loop + QStringLiteral("\n") + state;
  }
  if (c.kind == "orbit_learning") {
    const QString loop = tr("Orbit learning: gain %1, largest correction %2 mm after %3 cycles")
                             .arg(ModelText::number(c.gain), ModelText::mm(c.correctionMm))
                             .arg(c.updates);
    const QString from =
        tr("learning from %1, its filter leading by %2 s; |Q(1 − L·P)| ≤ %3 on the "
           "plant the planner believes")
            .arg(estimate(c.learnFrom.value_or(device::ContactEstimate::kGyro)),
                 ModelText::number(std::round(c.leadS * 1000.0) / 1000.0),
                 ModelText::number(std::round(c.convergence * 1000.0) / 1000.0));
    if (c.updates == 0) {
      return loop + QStringLiteral("\n") + from + QStringLiteral("\n") +
             tr("no whole cycle to learn from");
    }
    if (c.saturated) {
      return loop + QStringLiteral("\n") + from + QStringLiteral("\n") +
             tr("saturated: the correction is held at the limit of the fingers' travel or speed");
    }
    return loop + QStringLiteral("\n") + from + QStringLiteral("\n") + tr("learning");
  }
  return {};
}

QString RunSummaryText::estimate(device::ContactEstimate e) {
  switch (e) {
    case device::ContactEstimate::kGyro:
      return tr("the gyro's estimate Xce");
    case device::ContactEstimate::kKinematic:
      return tr("the kinematic estimate Xck");
    case device::ContactEstimate::kFused:
      break;
  }
  return tr("the fused estimate Xcf");
}

QString RunSummaryText::slip(const std::optional<double>& slipIndicator) {
  if (!slipIndicator) return tr("Slip indicator: not measured (no kinematic path)");
  return tr("Slip indicator: %1 (the gyro's path over the kinematic one)")
      .arg(ModelText::number(std::round(*slipIndicator * 1000.0) / 1000.0));
}

QString RunSummaryText::truth(const device::SessionTruthSummary& t, double targetDegPerS) {
  const QString tracking = ModelText::number(std::round(t.trackingErrorFinalMm * 100.0) / 100.0);
  if (!t.hasPose) {
    return tr("Simulation truth (a model, not data): final tracking error %1 mm").arg(tracking);
  }
  return tr("Simulation truth (a model, not data): final spin rate %1, final tracking error %2 mm")
      .arg(spinAgainstTarget(t.spinRateFinalDegPerS, targetDegPerS), tracking);
}

QString RunSummaryText::describe(const device::SessionSummary& s, const device::RunPlan& plan) {
  QStringList lines;
  lines << tr("Cycles: %1").arg(s.cycles);
  const double target = plan.kind == device::PlanKind::kSpin ? plan.spinDegPerS : 0.0;
  lines << tr("Final spin rate: %1").arg(spinAgainstTarget(s.spinRateFinalDegPerS, target));
  lines << tr("Final tracking error: %1 mm")
               .arg(ModelText::number(std::round(s.trackingErrorFinalMm * 100.0) / 100.0));
  // Older sessions were tracked by the gyro's estimate and record no choice.
  lines << tr("Tracked by %1")
               .arg(estimate(s.trackingEstimate.value_or(device::ContactEstimate::kGyro)));
  lines << slip(s.slipIndicator);
  if (s.controller) lines << controller(*s.controller);
  if (s.truth) lines << truth(*s.truth, target);
  return lines.join(QStringLiteral("\n"));
}

}  // namespace ballcloth::widgets
