#include "app/gui/bench_profile_binding.h"

namespace ballcloth::gui {

QString BenchProfileText::cannotOpen(const QString& path, const QString& why) {
  return tr("Could not open the bench profile %1: %2").arg(path, why);
}

ProfileOpen openBenchProfile(const QString& path, const widgets::ConnectionChoice& base,
                             const std::vector<device::PortInfo>& ports) {
  device::ProfileLoad load = device::loadBenchProfile(path.toStdString());
  if (!load.profile) {
    return {std::nullopt, BenchProfileText::cannotOpen(path, QString::fromStdString(load.error))};
  }
  OpenedProfile o;
  o.path = path;
  o.profile = std::move(*load.profile);
  o.note = QString::fromStdString(load.note);
  // The profile's ports replace the panel's: start from none so that it fills them.
  o.hand.serial.servoBaud = device::SerialHandPorts{}.servoBaud;
  device::applyBenchProfile(o.profile, ports, true, o.hand);
  o.choice = base;
  if (o.profile.servo) {
    o.choice.serial.servoPort = o.hand.serial.servoPort;
    o.choice.serial.servoBaud = o.hand.serial.servoBaud;
  }
  if (o.profile.imu) {
    o.choice.serial.imuPort = o.hand.serial.imuPort;
    o.choice.serial.imuBaud = o.hand.serial.imuBaud;
  }
  return {std::move(o), {}};
}

}  // namespace ballcloth::gui
