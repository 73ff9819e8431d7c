#include "widgets/panels/spin_panel.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QSignalBlocker>
#include <QStringList>
#include <cmath>
#include <numbers>

#include "device/run/run_plan.h"
#include "widgets/common/model_text.h"

namespace ballcloth::widgets {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// Rounds f up to the spin box's resolution so that the suggested value really fits.
double roundUpHz(double fHz) { return std::ceil(fHz * 100.0 - 1e-9) / 100.0; }

// One name/value row of the plan's table.
QString row(const QString& name, const QString& value) {
  return QStringLiteral("<tr><td>%1</td><td align=right>&nbsp;%2</td></tr>").arg(name, value);
}

}  // namespace

SpinPanel::SpinPanel(QWidget* parent) : QWidget(parent) {
  omega_ = new QDoubleSpinBox(this);
  omega_->setObjectName(QStringLiteral("spinRate"));
  omega_->setRange(0.0, 720.0);
  omega_->setDecimals(1);
  omega_->setSingleStep(5.0);
  omega_->setSuffix(QStringLiteral(" °/s"));
  omega_->setValue(device::kDefaultSpinDegPerS);
  f_ = new QDoubleSpinBox(this);
  f_->setObjectName(QStringLiteral("spinFrequency"));
  f_->setRange(0.05, 3.0);
  f_->setDecimals(2);
  f_->setSingleStep(0.05);
  f_->setSuffix(QStringLiteral(" Hz"));
  f_->setValue(device::kDefaultSpinFHz);
  omegaLabel_ = new QLabel(this);
  fLabel_ = new QLabel(this);
  result_ = new QLabel(this);
  result_->setObjectName(QStringLiteral("spinResult"));
  result_->setTextFormat(Qt::RichText);
  result_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  warning_ = new QLabel(this);
  warning_->setWordWrap(true);
  warning_->setStyleSheet(QStringLiteral("color: #b26a00;"));
  warning_->setObjectName(QStringLiteral("spinWarning"));
  identifiedNote_ = new QLabel(this);
  identifiedNote_->setObjectName(QStringLiteral("identifiedModelNote"));
  identifiedNote_->setWordWrap(true);
  identifiedNote_->setVisible(false);
  useFMin_ = new QPushButton(this);
  useFMin_->setObjectName(QStringLiteral("useSuggestedF"));
  exactBox_ = new QCheckBox(this);
  exactBox_->setObjectName(QStringLiteral("exactInverse"));
  closedLoopBox_ = new QCheckBox(this);
  closedLoopBox_->setObjectName(QStringLiteral("closedLoop"));
  loopStatus_ = new QLabel(this);
  loopStatus_->setObjectName(QStringLiteral("loopStatus"));
  loopStatus_->setWordWrap(true);
  exactJob_ = std::make_unique<LatestJob<ExactRequest, model::ExactPlan>>(
      [](const ExactRequest& r, TaskProgress&) {
        return model::planExactInput(r.orbit, r.map, r.params, r.zLimitMm);
      },
      [this](const ExactRequest&, model::ExactPlan result) {
        exact_ = std::move(result);
        showPlan();
        emit planChanged(plan_);
      });

  auto* form = new QFormLayout(this);
  form->addRow(omegaLabel_, omega_);
  form->addRow(fLabel_, f_);
  form->addRow(exactBox_);
  form->addRow(closedLoopBox_);
  form->addRow(loopStatus_);
  form->addRow(identifiedNote_);
  form->addRow(result_);
  form->addRow(warning_);
  form->addRow(useFMin_);

  connect(omega_, &QDoubleSpinBox::valueChanged, this, &SpinPanel::replan);
  connect(f_, &QDoubleSpinBox::valueChanged, this, &SpinPanel::replan);
  connect(useFMin_, &QPushButton::clicked, this, &SpinPanel::useLowestFittingF);
  connect(exactBox_, &QCheckBox::toggled, this, &SpinPanel::replan);
  // The loop plans its circles through the linear map: the two choices exclude each other.
  connect(closedLoopBox_, &QCheckBox::toggled, this, [this](bool on) {
    if (on) exactBox_->setChecked(false);
  });
  connect(exactBox_, &QCheckBox::toggled, this, [this](bool on) {
    if (on) closedLoopBox_->setChecked(false);
  });

  retranslate();
  replan();
}

void SpinPanel::setLinearMap(const model::LinearMap& map, double RMm) {
  request_.k = map.k;
  request_.B = map.B;
  request_.R = RMm;
  replan();
}

void SpinPanel::setTravelMm(double zLimitMm) {
  request_.zLimitMm = zLimitMm;
  replan();
}

void SpinPanel::setParams(const model::Params& p) {
  params_ = p;
  request_.R = p.R;
  replan();
}

void SpinPanel::setSpeedLimitMmPerS(double v) {
  request_.maxSpeedMmPerS = v;
  replan();
}

void SpinPanel::setIdentifiedModel(const std::optional<device::IdentifiedModel>& model) {
  identified_ = model;
  replan();
}

QString SpinPanel::identifiedModelText() const {
  if (!identified_) return {};
  const QLocale locale;
  QString text = tr("Plans with the identified model (k %1, spin efficiency %2).")
                     .arg(locale.toString(identified_->map.k, 'f', 4),
                          locale.toString(identified_->spinEfficiency, 'f', 3));
  if (auto e = device::validate(*identified_)) {
    return text + QLatin1Char('\n') +
           tr("The identified model cannot plan: %1").arg(QString::fromStdString(*e));
  }
  if (request_.k <= 0.0 || !plan_.ok) return text;
  text += QLatin1Char('\n') +
          tr("To spin the ball at %1 °/s, the circle is planned for %2 °/s (the target over the "
             "spin efficiency).")
              .arg(locale.toString(request_.omegaDegPerS, 'f', 1),
                   locale.toString(plan_.request.omegaDegPerS, 'f', 1));
  const double leadS = device::lagAdvanceS(request_.fHz, identified_->lagS);
  if (leadS > 0.0) {
    text += QLatin1Char('\n') +
            tr("The fingers move %1 ms ahead of the circle to make up for the servo lag of %2 ms.")
                .arg(locale.toString(leadS * 1e3, 'f', 0),
                     locale.toString(identified_->lagS * 1e3, 'f', 0));
  }
  return text;
}

bool SpinPanel::exactInverse() const { return exactBox_->isChecked(); }

void SpinPanel::setExactInverse(bool on) { exactBox_->setChecked(on); }

bool SpinPanel::closedLoop() const { return closedLoopBox_->isChecked(); }

void SpinPanel::setClosedLoop(bool on) { closedLoopBox_->setChecked(on); }

void SpinPanel::showLoopStatus(const std::optional<device::SessionController>& status) {
  loopStatusData_ = status;
  loopStatus_->setText(loopStatusText());
  loopStatus_->setStyleSheet(status && (status->saturated || status->belowNoiseFloor)
                                 ? QStringLiteral("color: #b26a00;")
                                 : QString());
}

QString SpinPanel::loopStatusText() const {
  if (!loopStatusData_ || loopStatusData_->kind != "spin_rate") return {};
  const device::SessionController& c = *loopStatusData_;
  QString text = tr("Closed loop: C = %1 mm, f = %2 Hz, estimated spin efficiency %3")
                     .arg(c.CMm, 0, 'f', 1)
                     .arg(c.fHz, 0, 'f', 2)
                     .arg(c.efficiency, 0, 'f', 2);
  if (c.belowNoiseFloor) {
    text += QStringLiteral("\n") +
            tr("Below the noise floor: the gyro resolves a spin from %1 °/s in a cycle (its noise "
               "%2 °/s), more than the target; holding the planned circle")
                .arg(c.noiseFloorDegPerS, 0, 'f', 3)
                .arg(c.gyroNoiseDps, 0, 'f', 2);
  } else if (c.saturated) {
    text += QStringLiteral("\n") +
            tr("Saturated: the target needs more travel or finger speed than the hand allows up "
               "to the highest f; holding the best feasible circle");
  } else if (c.updates == 0 && c.skipped == 0) {
    text += QStringLiteral("\n") + tr("Waiting for the first whole cycle");
  }
  if (c.updates > 0 || c.skipped > 0) {
    text += QStringLiteral("\n") +
            tr("%1 cycles counted, %2 not (ramps, within the gyro's noise or the wrong way); noise "
               "floor %3 °/s")
                .arg(c.updates)
                .arg(c.skipped)
                .arg(c.noiseFloorDegPerS, 0, 'f', 3);
  }
  return text;
}

device::RunPlan SpinPanel::runPlan() const {
  device::RunPlan p;
  p.kind = device::PlanKind::kSpin;
  p.spinDegPerS = request_.omegaDegPerS;
  p.fHz = request_.fHz;
  p.inverse = exactInverse() ? device::InverseKind::kExact : device::InverseKind::kLinear;
  return p;
}

void SpinPanel::setTarget(double omegaDegPerS, double fHz) {
  {
    const QSignalBlocker blockOmega(omega_);
    const QSignalBlocker blockF(f_);
    omega_->setValue(omegaDegPerS);
    f_->setValue(fHz);
  }
  replan();
}

bool SpinPanel::useLowestFittingF() {
  const double f = roundUpHz(plan_.fMinHz);
  if (plan_.fMinHz <= 0.0 || f > f_->maximum()) return false;
  f_->setValue(f);
  return plan_.fits;
}

model::SpinRequest SpinPanel::plannedRequest() const {
  if (!identified_) return request_;
  // The run's own compensation (device::resolvePlan() with an identified model), not a copy of it.
  model::Params geometry = params_;
  geometry.R = request_.R;
  model::SpinRequest planned = device::spinRequest(device::compensatedPlan(runPlan(), *identified_),
                                                   identified_->map, geometry, request_.zLimitMm);
  planned.maxSpeedMmPerS = request_.maxSpeedMmPerS;
  return planned;
}

void SpinPanel::replan() {
  request_.omegaDegPerS = omega_->value();
  request_.fHz = f_->value();
  if (request_.k > 0.0 && !(identified_ && device::validate(*identified_))) {
    plan_ = model::planSpin(plannedRequest());
  } else {
    plan_ = model::SpinPlan{};
    plan_.request = request_;
  }
  exact_.reset();
  if (exactInverse() && plan_.ok) {
    planExact();
  } else {
    exactJob_->discard();  // a plan for a request no longer asked for
  }
  showPlan();
  emit planChanged(plan_);
}

void SpinPanel::planExact() {
  model::Params params = params_;
  params.R = request_.R;
  // The map the circle was planned on: the identified one when it is in use.
  exactJob_->request(ExactRequest{plan_.orbit(), model::LinearMap{plan_.request.k, plan_.request.B},
                                  params, request_.zLimitMm});
}

void SpinPanel::showPlan() {
  useFMin_->setVisible(false);
  identifiedNote_->setText(identifiedModelText());
  identifiedNote_->setVisible(identified_.has_value());
  if (request_.k <= 0.0) {
    result_->setText(tr("Waiting for the fitted map (k, B) of this geometry…"));
    warning_->clear();
    return;
  }
  if (identified_ && device::validate(*identified_)) {
    result_->setText(tr("No plan"));
    warning_->clear();
    return;
  }
  if (!plan_.ok) {
    result_->setText(tr("No plan: %1").arg(ModelText::spinRequest(plan_).toHtmlEscaped()));
    warning_->clear();
    return;
  }
  QString html = QStringLiteral("<table>");
  html += row(tr("Circle radius C"), tr("%1 mm").arg(plan_.CMm, 0, 'f', 2));
  html += row(tr("Finger amplitude P1, P2"), tr("%1, %2 mm")
                                                 .arg(plan_.amplitudeMm[0], 0, 'f', 2)
                                                 .arg(plan_.amplitudeMm[1], 0, 'f', 2));
  html += row(tr("Phases"), tr("%1°, %2°")
                                .arg(plan_.phaseRad[0] * kDegPerRad, 0, 'f', 1)
                                .arg(plan_.phaseRad[1] * kDegPerRad, 0, 'f', 1));
  // The identified model expects the ball to turn the planned circle's angle times its spin
  // efficiency: the target over f.
  const double turnedRad =
      plan_.dthetaRadPerCycle * (identified_ ? identified_->spinEfficiency : 1.0);
  html += row(tr("Predicted angle per cycle"), tr("%1°").arg(turnedRad * kDegPerRad, 0, 'f', 2));
  html += row(tr("Axis tilt from vertical"), tr("%1°").arg(plan_.axisTiltRad * kDegPerRad, 0, 'f', 2));
  html += row(tr("Peak finger speed"), tr("%1 mm/s").arg(plan_.peakSpeedMmPerS, 0, 'f', 0));
  if (exactInverse()) html += exactRows();
  html += QStringLiteral("</table>");
  result_->setText(html);

  QStringList warnings;
  for (const model::SpinWarning& w : plan_.warnings) {
    // The exact inverse is the answer to the linear map's limited range.
    if (exactInverse() && w.code == model::SpinWarningCode::kBeyondLinearMap) continue;
    model::SpinWarning shown = w;
    // "for X °/s use f >= fMin": the operator's target, whose compensated circle fMin fits.
    if (w.code == model::SpinWarningCode::kExceedsTravel) {
      shown.omegaDegPerS = request_.omegaDegPerS;
    }
    warnings << ModelText::spinWarning(shown);
  }
  if (exactInverse() && exact_) {
    if (!exact_->ok) {
      warnings << tr("Exact inverse: %1").arg(ModelText::exactPlan(*exact_));
    } else if (!exact_->plan->fits()) {
      warnings << tr("The exact input reaches %1 mm, beyond the travel of ±%2 mm.")
                      .arg(ModelText::mm(exact_->plan->peakMm().maxCoeff()),
                           ModelText::mm(request_.zLimitMm));
    }
  }
  if (!plan_.fits) {
    // planSpin's warnings already say by how much P exceeds the travel; add it only if not.
    if (warnings.isEmpty()) {
      warnings << tr("P = %1 mm exceeds the travel of ±%2 mm.")
                      .arg(ModelText::mm(plan_.PMm), ModelText::mm(request_.zLimitMm));
    }
    const double suggested = roundUpHz(plan_.fMinHz);
    if (plan_.fMinHz > 0.0 && suggested <= f_->maximum()) {
      useFMin_->setText(tr("Use f = %1 Hz (lowest that fits)").arg(ModelText::number(suggested)));
      useFMin_->setVisible(true);
    }
  }
  warning_->setText(warnings.join(QLatin1Char('\n')));
}

QString SpinPanel::exactRows() const {
  if (!exact_) return row(tr("Exact inverse"), tr("planning…"));
  if (!exact_->ok) return row(tr("Exact inverse"), tr("failed"));
  const model::ExactPlanReport& r = exact_->report;
  return row(tr("Exact input peaks z1, z2"), tr("%1, %2 mm")
                                                 .arg(exact_->plan->peakMm()[0], 0, 'f', 2)
                                                 .arg(exact_->plan->peakMm()[1], 0, 'f', 2)) +
         row(tr("Exact input peak speed"), tr("%1 mm/s").arg(r.peakSpeedMmPerS, 0, 'f', 0)) +
         row(tr("Linear input would miss the circle by"),
             tr("%1 mm").arg(r.linearContactErrorMm, 0, 'f', 2)) +
         row(tr("Interpolation error (%1 points)").arg(r.points),
             tr("%1 µm").arg(r.maxContactErrorMm * 1e3, 0, 'g', 2));
}

void SpinPanel::retranslate() {
  exactBox_->setText(tr("Exact inverse"));
  exactBox_->setToolTip(
      tr("Plan the fingertip input through the exact equilibrium model instead of the linear map "
         "(better beyond C ≈ 10 mm)"));
  closedLoopBox_->setText(tr("Closed loop (adapt C and f)"));
  closedLoopBox_->setToolTip(
      tr("Measure each cycle's spin with the IMU and adapt the circle radius C, then f, until the "
         "spin meets the target"));
  loopStatus_->setText(loopStatusText());
  omegaLabel_->setText(tr("Target spin rate"));
  fLabel_->setText(tr("Contact frequency f"));
  omega_->setToolTip(tr("Counter-clockwise spin about the vertical, seen from above"));
  showPlan();
}

void SpinPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

}  // namespace ballcloth::widgets
