#include "app/gui/app_settings.h"

#include <QDir>
#include <QtGlobal>
#include <QSettings>
#include <QStandardPaths>
#include <QVariantList>
#include <cmath>
#include <exception>
#include <nlohmann/json.hpp>

#include "device/recording/session_plan.h"

namespace ballcloth::gui {

AppSettings::AppSettings(const QString& filePath)
    : s_(filePath.isEmpty()
             ? std::make_unique<QSettings>(QSettings::IniFormat, QSettings::UserScope,
                                           QStringLiteral("ballcloth"), QStringLiteral("ballcloth"))
             : std::make_unique<QSettings>(filePath, QSettings::IniFormat)) {}

AppSettings::~AppSettings() = default;

model::Params AppSettings::params() const {
  model::Params p;
  p.a = s_->value(QStringLiteral("model/a"), p.a).toDouble();
  p.A = s_->value(QStringLiteral("model/A"), p.A).toDouble();
  p.R = s_->value(QStringLiteral("model/R"), p.R).toDouble();
  if (model::validate(p)) return model::Params{};  // a damaged file falls back to the bench
  return p;
}

void AppSettings::setParams(const model::Params& p) {
  s_->setValue(QStringLiteral("model/a"), p.a);
  s_->setValue(QStringLiteral("model/A"), p.A);
  s_->setValue(QStringLiteral("model/R"), p.R);
}

widgets::ConnectionChoice AppSettings::connection() const {
  widgets::ConnectionChoice c;
  const bool serial = s_->value(QStringLiteral("connection/kind")).toString() == QLatin1String("serial");
  c.kind = serial ? device::HandKind::kSerial : device::HandKind::kSimulated;
  c.serial.servoPort = s_->value(QStringLiteral("connection/servoPort")).toString().toStdString();
  c.serial.imuPort = s_->value(QStringLiteral("connection/imuPort")).toString().toStdString();
  c.serial.servoBaud = s_->value(QStringLiteral("connection/servoBaud"), c.serial.servoBaud).toInt();
  c.serial.imuBaud = s_->value(QStringLiteral("connection/imuBaud"), c.serial.imuBaud).toInt();
  // The bench model as its JSON (device/simulation/bench_model.h). One that no longer reads
  // (edited by hand, or from a version with other fields) leaves the ideal bench.
  const std::string bench =
      s_->value(QStringLiteral("connection/benchModel")).toString().toStdString();
  if (!bench.empty()) {
    try {
      c.bench = device::benchModelFromJson(nlohmann::json::parse(bench));
    } catch (const std::exception& e) {
      qWarning("settings: connection/benchModel does not read (%s); using the ideal bench", e.what());
      c.bench = device::BenchModel{};
    }
  }
  return c;
}

void AppSettings::setConnection(const widgets::ConnectionChoice& c) {
  s_->setValue(QStringLiteral("connection/kind"), c.kind == device::HandKind::kSerial
                                                      ? QStringLiteral("serial")
                                                      : QStringLiteral("simulated"));
  s_->setValue(QStringLiteral("connection/servoPort"), QString::fromStdString(c.serial.servoPort));
  s_->setValue(QStringLiteral("connection/imuPort"), QString::fromStdString(c.serial.imuPort));
  s_->setValue(QStringLiteral("connection/servoBaud"), c.serial.servoBaud);
  s_->setValue(QStringLiteral("connection/imuBaud"), c.serial.imuBaud);
  s_->setValue(QStringLiteral("connection/benchModel"),
               QString::fromStdString(device::toJson(c.bench).dump()));
}

double AppSettings::spinDegPerS() const {
  return s_->value(QStringLiteral("spin/degPerS"), device::kDefaultSpinDegPerS).toDouble();
}
double AppSettings::spinFHz() const {
  return s_->value(QStringLiteral("spin/fHz"), device::kDefaultSpinFHz).toDouble();
}

void AppSettings::setSpin(double degPerS, double fHz) {
  s_->setValue(QStringLiteral("spin/degPerS"), degPerS);
  s_->setValue(QStringLiteral("spin/fHz"), fHz);
}

model::Orbit AppSettings::orbit() const {
  model::Orbit o;
  const auto type = model::orbitTypeFromString(
      s_->value(QStringLiteral("orbit/type"), QStringLiteral("circle")).toString().toStdString());
  o.type = type.value_or(model::OrbitType::kCircle);
  o.param = s_->value(QStringLiteral("orbit/param"), o.param).toDouble();
  o.amplitudeMm = s_->value(QStringLiteral("orbit/amplitudeMm"), o.amplitudeMm).toDouble();
  o.fHz = s_->value(QStringLiteral("orbit/fHz"), o.fHz).toDouble();
  if (model::validate(o)) return model::Orbit{};
  return o;
}

void AppSettings::setOrbit(const model::Orbit& o) {
  s_->setValue(QStringLiteral("orbit/type"), QString::fromUtf8(model::toString(o.type).data(),
                                                               static_cast<int>(model::toString(o.type).size())));
  s_->setValue(QStringLiteral("orbit/param"), o.param);
  s_->setValue(QStringLiteral("orbit/amplitudeMm"), o.amplitudeMm);
  s_->setValue(QStringLiteral("orbit/fHz"), o.fHz);
}

QString AppSettings::recordDir() const {
  const QString fallback =
      QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).filePath(QStringLiteral("sessions"));
  return s_->value(QStringLiteral("recording/dir"), fallback).toString();
}

void AppSettings::setRecordDir(const QString& dir) { s_->setValue(QStringLiteral("recording/dir"), dir); }

QString AppSettings::benchProfilePath() const {
  return s_->value(QStringLiteral("bench/profile")).toString();
}
void AppSettings::setBenchProfilePath(const QString& path) {
  s_->setValue(QStringLiteral("bench/profile"), path);
}

QString AppSettings::language() const { return s_->value(QStringLiteral("ui/language")).toString(); }
void AppSettings::setLanguage(const QString& lang) { s_->setValue(QStringLiteral("ui/language"), lang); }

QByteArray AppSettings::windowGeometry() const {
  return s_->value(QStringLiteral("window/geometry")).toByteArray();
}
QByteArray AppSettings::windowState() const {
  return s_->value(QStringLiteral("window/state")).toByteArray();
}

void AppSettings::setWindowLayout(const QByteArray& geometry, const QByteArray& state) {
  s_->setValue(QStringLiteral("window/geometry"), geometry);
  s_->setValue(QStringLiteral("window/state"), state);
}

std::optional<widgets::ClothView::CameraPose> AppSettings::cameraPose() const {
  const QVariantList v = s_->value(QStringLiteral("view/camera")).toList();
  if (v.size() != 9) return std::nullopt;
  double x[9];
  for (int i = 0; i < 9; ++i) {
    bool ok = false;
    x[i] = v[i].toDouble(&ok);
    if (!ok || !std::isfinite(x[i])) return std::nullopt;
  }
  widgets::ClothView::CameraPose pose;
  pose.position = {x[0], x[1], x[2]};
  pose.focalPoint = {x[3], x[4], x[5]};
  pose.viewUp = {x[6], x[7], x[8]};
  if ((pose.position - pose.focalPoint).norm() < 1e-9 || pose.viewUp.norm() < 1e-9) return std::nullopt;
  return pose;
}

void AppSettings::setCameraPose(const widgets::ClothView::CameraPose& pose) {
  QVariantList v;
  for (const Eigen::Vector3d* p : {&pose.position, &pose.focalPoint, &pose.viewUp}) {
    for (int i = 0; i < 3; ++i) v << (*p)[i];
  }
  s_->setValue(QStringLiteral("view/camera"), v);
}

void AppSettings::sync() { s_->sync(); }
QString AppSettings::fileName() const { return s_->fileName(); }

}  // namespace ballcloth::gui
