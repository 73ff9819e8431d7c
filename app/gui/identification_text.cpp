#include "app/gui/identification_text.h"

#include <QDir>
#include <QLocale>

#include "widgets/common/model_text.h"

namespace ballcloth::gui {
namespace {

QString fixed(double v, int decimals) { return QLocale().toString(v, 'f', decimals); }

QString pm(double value, double stdError, int decimals) {
  return QStringLiteral("%1 ± %2").arg(fixed(value, decimals), fixed(stdError, decimals));
}

QString vector(const Eigen::Vector3d& v, int decimals) {
  return QStringLiteral("(%1, %2, %3)")
      .arg(fixed(v.x(), decimals), fixed(v.y(), decimals), fixed(v.z(), decimals));
}

QString folderName(const QString& dir) { return QDir(dir).dirName(); }

}  // namespace

QString IdentificationText::failure(const SessionIdentificationResult& r) {
  const device::SessionIdentification& id = r.identification;
  if (r.refused()) return widgets::ModelText::identificationRefusal(id.fit.refusal, id.fit.refusalValue);
  // Reading the files or the planner's own fit failed: the device layer's English names the file
  // or the field, which no translation could do better.
  return tr("cannot identify from it: %1").arg(QString::fromStdString(id.error));
}

QString IdentificationText::summary(const SessionIdentificationResult& r) {
  if (r.identification.ok) return tr("%1: identified").arg(folderName(r.dir));
  return tr("%1: not identified").arg(folderName(r.dir));
}

QString IdentificationText::report(const SessionIdentificationResult& r) {
  const device::SessionIdentification& id = r.identification;
  if (!id.ok) return tr("%1 cannot be identified: %2").arg(r.dir, failure(r));
  const device::IdentifiedModel& m = id.model;
  QStringList lines;
  lines << tr("Identified from %1 (%2 IMU samples, %3 s)")
               .arg(QString::fromStdString(m.session), QString::number(m.samples),
                    fixed(m.durationS, 1));
  lines << tr("k (effective): %1").arg(pm(m.map.k, m.kStdError, 4));
  lines << tr("k of the planner: %1 (gain ratio %2: roll efficiency and geometry together)")
               .arg(fixed(m.kModel, 4), fixed(m.gainRatio(), 3));
  lines << tr("B column angles: %1°, %2°")
               .arg(pm(m.columnDeg[0], m.columnStdErrorDeg[0], 2),
                    pm(m.columnDeg[1], m.columnStdErrorDeg[1], 2));
  lines << tr("B: (%1, %2) (%3, %4)")
               .arg(fixed(m.map.B(0, 0), 4), fixed(m.map.B(0, 1), 4), fixed(m.map.B(1, 0), 4),
                    fixed(m.map.B(1, 1), 4));
  lines << tr("Spin efficiency: %1").arg(pm(m.spinEfficiency, m.spinEfficiencyStdError, 3));
  lines << tr("Servo lag: %1 ms").arg(pm(m.lagS * 1000.0, m.lagStdErrorS * 1000.0, 1));
  if (m.gyroBiasDps) {
    lines << tr("Gyro bias: %1 °/s ± %2 (from %3 s at rest)")
                 .arg(vector(*m.gyroBiasDps, 3), vector(m.gyroBiasStdErrorDps, 3),
                      fixed(id.fit.restS, 1));
  } else {
    lines << tr("Gyro bias: not identified, no rest of at least %1 s (taken as 0)")
                 .arg(widgets::ModelText::number(model::kMinRestS));
  }
  lines << tr("Residual: %1 mm rms").arg(fixed(m.residualMm, 3));
  return lines.join(QLatin1Char('\n'));
}

QString IdentificationText::planningModel(const device::IdentifiedModel* inUse) {
  if (!inUse) return tr("Plans with the nominal model");
  return tr("Plans with the identified model (k %1, spin efficiency %2)")
      .arg(fixed(inUse->map.k, 4), fixed(inUse->spinEfficiency, 3));
}

QString IdentificationText::planningModelSource(const device::IdentifiedModel* inUse) {
  if (!inUse) return tr("The runs plan with the planner's geometry and its fitted map.");
  return tr("Identified from %1").arg(QString::fromStdString(inUse->session));
}

}  // namespace ballcloth::gui
