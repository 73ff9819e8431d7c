#include "app/gui/bench_profile_binding.h"

#include <filesystem>
#include <system_error>

#include "widgets/common/device_text.h"

namespace ballcloth::gui {

QString BenchProfileText::cannotOpen(const QString& path, const QString& why) {
  return tr("Could not open the bench profile %1: %2").arg(path, why);
}

ProfileOpen openBenchProfile(const QString& path, const widgets::ConnectionChoice& base,
                             const std::vector<device::PortInfo>& ports, ProfilePorts portsRule) {
  device::ProfileLoad load = device::loadBenchProfile(path.toStdString());
  if (!load.profile) {
    ProfileOpen refused;
    refused.error =
        BenchProfileText::cannotOpen(path, widgets::DeviceText::benchProfileProblem(load.problem));
    std::error_code ec;
    refused.missing = load.problem.code == device::ProfileProblemCode::kUnreadable &&
                      !std::filesystem::exists(path.toStdString(), ec);
    return refused;
  }
  OpenedProfile o;
  o.path = path;
  o.profile = std::move(*load.profile);
  if (load.fromCalibrationFile) o.note = widgets::DeviceText::profileFromCalibrationNote();
  // Start from no ports, so that the profile's fill them all; the rule then says which are used.
  o.hand.serial.servoBaud = device::SerialHandPorts{}.servoBaud;
  device::applyBenchProfile(o.profile, ports, true, o.hand);
  o.choice = base;
  const auto take = [portsRule](std::string& port, int& baud, const std::string& profilePort,
                                int profileBaud) {
    if (portsRule == ProfilePorts::kKeep) return;
    if (portsRule == ProfilePorts::kFillEmpty && !port.empty()) return;
    port = profilePort;
    baud = profileBaud;
  };
  if (o.profile.servo) {
    take(o.choice.serial.servoPort, o.choice.serial.servoBaud, o.hand.serial.servoPort,
         o.hand.serial.servoBaud);
  }
  if (o.profile.imu) {
    take(o.choice.serial.imuPort, o.choice.serial.imuBaud, o.hand.serial.imuPort,
         o.hand.serial.imuBaud);
  }
  return {std::move(o), {}, false};
}

}  // namespace ballcloth::gui
