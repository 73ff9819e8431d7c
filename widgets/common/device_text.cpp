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

QString DeviceText::runFailure(const device::RunFailure& f) {
  using Code = device::RunFailureCode;
  const QString detail = QString::fromStdString(f.detail);
  switch (f.code) {
    case Code::kNone:
      return {};
    case Code::kAlreadyStarted:
      return tr("The run has already been started.");
    case Code::kInvalidParams:
      return tr("Not a usable geometry: %1").arg(detail);
    case Code::kBadDuration:
      return tr("The run duration must be positive, got %1 s.").arg(ModelText::number(f.value));
    case Code::kFitFailed:
      return f.fit ? tr("The linear fit failed: %1").arg(ModelText::fitStatus(*f.fit))
                   : tr("The linear fit failed.");
    case Code::kNoPlan:
      return f.travel ? ModelText::spinWarning(*f.travel) : tr("No plan: %1").arg(detail);
    case Code::kPositioningTimeout:
      return tr("The fingertips did not reach the start position (%1, %2) mm within %3 s.")
          .arg(ModelText::mm(f.x), ModelText::mm(f.y), ModelText::number(f.value));
    case Code::kRecording:
      return tr("Recording failed: %1").arg(detail);
    case Code::kTorqueOff:
      return f.detail.empty() ? tr("The torque went off during the run.")
                              : tr("The torque went off during the run: %1")
                                    .arg(handMessage(f.detail));
    case Code::kStalled:
      return tr("No samples from the hand for %1 s.").arg(ModelText::number(f.value));
  }
  return {};
}

}  // namespace ballcloth::widgets
