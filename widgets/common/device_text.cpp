#include "widgets/common/device_text.h"

#include <QRegularExpression>

#include "device/hand/safety_limits.h"
#include "widgets/common/model_text.h"

namespace ballcloth::widgets {

QString DeviceText::handDescription(const device::HandOptions& o,
                                    std::optional<long> replaySamples) {
  switch (o.kind) {
    case device::HandKind::kSimulated:
      return tr("simulated hand (a %1 mm, A %2 mm, R %3 mm; IMU %4 Hz, rolling efficiency %5)")
          .arg(ModelText::number(o.params.a), ModelText::number(o.params.A),
               ModelText::number(o.params.R), ModelText::number(o.simulated.imuRateHz),
               ModelText::number(o.simulated.imu.rollingEfficiency));
    case device::HandKind::kSerial:
      return tr("serial hand: servos on %1, IMU on %2")
          .arg(QString::fromStdString(o.serial.servoPort),
               QString::fromStdString(o.serial.imuPort));
    case device::HandKind::kReplay: {
      const QString dir = QString::fromStdString(o.replayDir.string());
      if (!replaySamples) return tr("replay of %1").arg(dir);
      return tr("replay of %1 (%n samples)", nullptr, static_cast<int>(*replaySamples)).arg(dir);
    }
  }
  return {};
}

QString DeviceText::handMessage(const std::string& message) {
  // The safety layer's fixed words (device/hand/safety_limits.cpp), the same on every hand.
  if (message == device::kTorqueRefusedMessage) {
    return tr("torque refused: clear the emergency stop first");
  }
  if (message == "emergency stop: torque off until the stop is cleared") {
    return tr("emergency stop: torque off until the stop is cleared");
  }
  if (message == "emergency stop cleared: turn the torque on to continue") {
    return tr("emergency stop cleared: turn the torque on to continue");
  }
  static const QRegularExpression command(QStringLiteral(
      "^watchdog: no fingertip command for more than (\\d+) ms, torque turned off$"));
  static const QRegularExpression imu(
      QStringLiteral("^watchdog: IMU link silent for more than (\\d+) ms, torque turned off$"));
  const QString text = QString::fromStdString(message);
  if (const auto m = command.match(text); m.hasMatch()) {
    return tr("watchdog: no fingertip command for more than %1 ms, torque turned off")
        .arg(m.captured(1));
  }
  if (const auto m = imu.match(text); m.hasMatch()) {
    return tr("watchdog: IMU link silent for more than %1 ms, torque turned off")
        .arg(m.captured(1));
  }
  return text;
}

}  // namespace ballcloth::widgets
