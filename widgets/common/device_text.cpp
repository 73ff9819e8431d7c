#include "widgets/common/device_text.h"

#include <QRegularExpression>

#include "device/hand/safety_limits.h"
#include "widgets/common/model_text.h"

namespace ballcloth::widgets {

QString DeviceText::handDescription(const device::HandOptions& o,
                                    std::optional<long> replaySamples) {
  switch (o.kind) {
    case device::HandKind::kSimulated:
      return tr("simulated hand (a %1 mm, A %2 mm, R %3 mm; IMU %4 Hz, roll efficiency %5, spin "
                "efficiency %6)")
          .arg(ModelText::number(o.params.a), ModelText::number(o.params.A),
               ModelText::number(o.params.R), ModelText::number(o.simulated.imuRateHz),
               ModelText::number(o.simulated.imu.rollEfficiency),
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

QString DeviceText::transportError(device::TransportError error, const QString& port) {
  using device::TransportError;
  switch (error) {
    case TransportError::kNone:
      return {};
    case TransportError::kNotFound:
      return tr("%1 does not exist: check that the device is plugged in and powered, and the port "
                "name; after a replug the port may have a new name.")
          .arg(port);
    case TransportError::kPermissionDenied:
      return tr("Permission denied on %1: add your user to the dialout group (sudo usermod -aG "
                "dialout $USER, then log out and in again) or give the device a udev rule.")
          .arg(port);
    case TransportError::kBusy:
      return tr("%1 is busy: another program holds it open (another ballcloth, a serial monitor, "
                "ModemManager); close it. `fuser %1` shows which process.")
          .arg(port);
    case TransportError::kNotSerialDevice:
      return tr("%1 is not a serial device: choose a serial port (/dev/ttyUSB*, /dev/ttyACM*, "
                "/dev/rfcomm*) or a pseudo-terminal.")
          .arg(port);
    case TransportError::kBadSettings:
      return tr("%1 does not accept the baud rate or line settings.").arg(port);
    case TransportError::kNotOpen:
      return tr("%1 is not open.").arg(port);
    case TransportError::kDisconnected:
      return tr("%1 went away (unplugged, powered off or the simulator stopped); reconnect it.")
          .arg(port);
    case TransportError::kIo:
      return tr("%1 cannot be used: the operating system reported an error.").arg(port);
  }
  return {};
}

QString DeviceText::calibrationProblem(const device::dxl::CalibrationProblem& p) {
  using Code = device::dxl::CalibrationProblemCode;
  const QString field = QStringLiteral("fingers[%1].%2")
                            .arg(p.finger - 1)
                            .arg(QString::fromStdString(p.field));
  switch (p.code) {
    case Code::kNone:
      return {};
    case Code::kUnreadable:
      return tr("the file is missing or not readable");
    case Code::kNotJson:
      return tr("not valid JSON (the file is damaged or truncated)");
    case Code::kNotObject:
      return tr("the top level must be a JSON object");
    case Code::kNotCalibration:
      return tr("not a fingertip calibration (\"format\" must be "
                "\"ballcloth-fingertip-calibration\")");
    case Code::kVersion:
      return tr("unsupported calibration version (this program reads version 1)");
    case Code::kFingerCount:
      return tr("\"fingers\" must be an array of exactly 2 entries");
    case Code::kFingerNotObject:
      return tr("fingers[%1] is not an object").arg(p.finger - 1);
    case Code::kMissing:
      return tr("%1 is missing").arg(field);
    case Code::kNotInteger:
      return tr("%1 must be an integer").arg(field);
    case Code::kNotNumber:
      return tr("%1 must be a number").arg(field);
    case Code::kOutOfRange: {
      QString range = tr("a positive number");
      if (p.field == "servo_id") range = QStringLiteral("0..252");
      if (p.field == "zero_ticks") range = QStringLiteral("0..4095");
      if (p.field == "sign") range = tr("1 or -1");
      return tr("%1 must be %2, got %3").arg(field, range, ModelText::number(p.value));
    }
    case Code::kSameServoId:
      return tr("both fingers use servo id %1").arg(ModelText::number(p.value));
    case Code::kWriteFailed:
      return tr("the file could not be written: %1").arg(QString::fromStdString(p.detail));
  }
  return {};
}

QString DeviceText::benchProfileProblem(const device::ProfileProblem& p) {
  using Code = device::ProfileProblemCode;
  const QString field = QString::fromStdString(p.field);
  const QString value = QString::fromStdString(p.value);
  const QString range =
      QStringLiteral("%1..%2").arg(ModelText::number(p.lo), ModelText::number(p.hi));
  // "…, got X" when the file had a value there.
  const auto got = [&value](const QString& text) {
    return value.isEmpty() ? text : tr("%1, got %2").arg(text, value);
  };
  // A file that cannot be read as JSON at all is worded as a calibration file's is.
  using FileCode = device::dxl::CalibrationProblemCode;
  const auto file = [](FileCode code) {
    device::dxl::CalibrationProblem problem;
    problem.code = code;
    return calibrationProblem(problem);
  };
  switch (p.code) {
    case Code::kNone:
      return {};
    case Code::kUnreadable:
      return file(FileCode::kUnreadable);
    case Code::kNotJson:
      return file(FileCode::kNotJson);
    case Code::kNotObject:
      return file(FileCode::kNotObject);
    case Code::kNotProfile:
      return got(
          tr("not a bench profile (\"format\" must be \"%1\", or the file a fingertip "
             "calibration)")
              .arg(QString::fromUtf8(device::kBenchProfileFormat.data(),
                                     static_cast<qsizetype>(device::kBenchProfileFormat.size()))));
    case Code::kBadVersion:
      return got(tr("\"version\" must be a whole number from 1"));
    case Code::kNewerVersion:
      return tr("version %1 is newer than this program reads (up to %2): use a newer ballcloth")
          .arg(value)
          .arg(device::kBenchProfileVersion);
    case Code::kUnknownField:
      return tr("%1 is not a field of a bench profile").arg(field);
    case Code::kNotAnObject:
      return got(tr("%1 must be a JSON object").arg(field));
    case Code::kNotObjectOrNull:
      return got(tr("%1 must be a JSON object or null").arg(field));
    case Code::kNotText:
      return got(tr("%1 must be text").arg(field));
    case Code::kNotNumber:
      return got(tr("%1 must be a number").arg(field));
    case Code::kNotWholeNumber:
      return got(tr("%1 must be a whole number %2").arg(field, range));
    case Code::kNotThreeNumbers:
      return got(tr("%1 must be 3 numbers [x, y, z]").arg(field));
    case Code::kOutOfRange:
      return got(tr("%1 must be within %2").arg(field, range));
    case Code::kBadGeometry:
      return tr("geometry: %1").arg(ModelText::params(p.geometry));
    case Code::kBadCalibration:
      return p.field.empty() ? calibrationProblem(p.calibration)
                             : tr("%1: %2").arg(field, calibrationProblem(p.calibration));
    case Code::kUnexpected:
      return tr("unexpected content: %1").arg(QString::fromStdString(p.detail));
  }
  return {};
}

QString DeviceText::profileFromCalibrationNote() {
  return tr(
      "a fingertip calibration file: read as a bench profile with only the calibration (no "
      "ports, IMU bias or geometry); save the profile to keep the rest");
}

QString DeviceText::connectFailure(const device::ConnectFailure& f) {
  using Code = device::ConnectFailureCode;
  const QString port = QString::fromStdString(f.port);
  const QString link =
      f.link == device::HandLink::kServoBus ? tr("Servo bus on %1").arg(port) : tr("IMU on %1").arg(port);
  switch (f.code) {
    case Code::kNone:
      return {};
    case Code::kInvalidOptions:
      return tr("The hand's settings are not usable: %1")
          .arg(QString::fromStdString(f.message));
    case Code::kMissingPorts:
      return tr("The serial hand needs both ports: the servo bus adapter and the IMU's serial or "
                "Bluetooth port.");
    case Code::kSamePort:
      return tr("The servo and IMU ports are the same path (%1): choose two ports.").arg(port);
    case Code::kPortOpen:
      return tr("%1: %2").arg(link, transportError(f.transport, port));
    case Code::kServosSilent:
      return tr("Servo bus on %1: the fingertip servos do not answer; check the IDs, the baud "
                "rate and the bus power (Bench > Servos… scans the bus).")
          .arg(port);
    case Code::kServoSetup:
      return tr("Servo bus on %1: the servos answered but refused their position limits or bus "
                "watchdog; check that no other program drives them.")
          .arg(port);
    case Code::kImuSilent:
      return tr("IMU on %1: no WitMotion frames at any common baud rate; check that the IMU is "
                "powered and paired, and the port.")
          .arg(port);
    case Code::kNoEquilibrium:
      return tr("The simulated ball has no equilibrium on this geometry at the start heights: %1")
          .arg(ModelText::noEquilibrium(f.noEquilibrium));
    case Code::kSessionUnreadable:
      return tr("%1 cannot be replayed: %2").arg(port, QString::fromStdString(f.message));
  }
  return QString::fromStdString(f.message);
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
