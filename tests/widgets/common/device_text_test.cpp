#include "widgets/common/device_text.h"

#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QTranslator>

#include "device/hand/replay_hand.h"
#include "device/hand/safety_limits.h"
#include "device/hand/simulated_hand.h"
#include "tests/widgets/common/scoped_translator_support.h"

namespace ballcloth::widgets {
namespace {

// Every DeviceText string comes back marked, so one that skips tr() shows.
class MarkingTranslator : public QTranslator {
 public:
  QString translate(const char* context, const char* source, const char* = nullptr,
                    int n = -1) const override {
    if (QByteArrayView(context) != "ballcloth::widgets::DeviceText") return {};
    QString s = QStringLiteral("訳") + QString::fromUtf8(source);
    if (n >= 0) s.replace(QStringLiteral("%n"), QString::number(n));
    return s;
  }
  bool isEmpty() const override { return false; }
};

using Translated = ScopedTranslator<MarkingTranslator>;

device::RecordedSession session(int rows) {
  device::RecordedSession s;
  s.ok = true;
  s.dir = "/data/sessions/20261215-050000";
  for (int i = 0; i < rows; ++i) {
    device::SessionRow r;
    r.sample.tS = 0.02 * i;
    s.samples.rows.push_back(r);
  }
  return s;
}

// Untranslated, the GUI's words for a hand are the hand's own (Hand::describe()), number for
// number: the same facts, from the options the GUI created it with.
TEST(DeviceText, UntranslatedTheHandDescriptionIsTheHandsOwn) {
  device::HandOptions o;
  o.kind = device::HandKind::kSimulated;
  o.params.a = 70.0;
  o.simulated.params = o.params;
  o.simulated.imuRateHz = 100.0;
  o.simulated.imu.rollingEfficiency = 0.85;
  EXPECT_EQ(DeviceText::handDescription(o).toStdString(),
            device::SimulatedHand(o.simulated).describe());
  device::HandOptions replay;
  replay.kind = device::HandKind::kReplay;
  replay.replayDir = "/data/sessions/20261215-050000";
  EXPECT_EQ(DeviceText::handDescription(replay, 7).toStdString(),
            device::ReplayHand(session(7)).describe());
  device::HandOptions serial;
  serial.kind = device::HandKind::kSerial;
  serial.serial.servoPort = "/dev/ttyUSB0";
  serial.serial.imuPort = "/dev/rfcomm0";
  EXPECT_EQ(DeviceText::handDescription(serial),
            QStringLiteral("serial hand: servos on /dev/ttyUSB0, IMU on /dev/rfcomm0"));
}

TEST(DeviceText, EveryHandDescriptionGoesThroughTr) {
  Translated ja;
  for (device::HandKind kind :
       {device::HandKind::kSimulated, device::HandKind::kSerial, device::HandKind::kReplay}) {
    device::HandOptions o;
    o.kind = kind;
    o.replayDir = "/data/s";
    EXPECT_TRUE(DeviceText::handDescription(o).startsWith(QStringLiteral("訳")))
        << static_cast<int>(kind);
  }
  device::HandOptions replay;
  replay.kind = device::HandKind::kReplay;
  replay.replayDir = "/data/s";
  EXPECT_EQ(DeviceText::handDescription(replay, 12),
            QStringLiteral("訳replay of /data/s (12 samples)"));
}

// The safety layer's messages, made by the real SafetyLimits on a clock of our own, each come
// through the translator with their numbers; anything else passes as it is.
TEST(DeviceText, TheSafetyMessagesAreTranslated) {
  std::vector<std::string> messages;
  {
    device::SafetyLimits s;
    s.reset(0.0, {0, 0});
    s.emergencyStop();
    messages.push_back(s.message());
    s.setTorque(true, 0.1);
    messages.push_back(s.message());
    EXPECT_EQ(messages.back(), device::kTorqueRefusedMessage);
    s.clearEmergencyStop();
    messages.push_back(s.message());
  }
  {
    device::SafetyLimits s;  // commands stop, the IMU goes on
    s.reset(0.0, {0, 0});
    s.setTorque(true, 0.0);
    s.noteImuSample(0.5);
    EXPECT_FALSE(s.update(0.5));
    EXPECT_EQ(s.trip(), device::SafetyTrip::kCommandSilence);
    messages.push_back(s.message());
  }
  {
    device::SafetyLimits s;  // the IMU stops, commands go on
    s.reset(0.0, {0, 0});
    s.setTorque(true, 0.0);
    s.limitCommand(0.5, {0, 0});
    EXPECT_FALSE(s.update(0.5));
    EXPECT_EQ(s.trip(), device::SafetyTrip::kImuSilence);
    messages.push_back(s.message());
  }
  Translated ja;
  for (const std::string& m : messages) {
    const QString text = DeviceText::handMessage(m);
    EXPECT_TRUE(text.startsWith(QStringLiteral("訳"))) << m;
    EXPECT_EQ(text.mid(1).toStdString(), m) << "the numbers stay";
  }
  EXPECT_EQ(DeviceText::handMessage("IMU on /dev/rfcomm0: 12 bad frames"),
            QStringLiteral("IMU on /dev/rfcomm0: 12 bad frames"));
  EXPECT_EQ(DeviceText::handMessage(""), QString());
}

}  // namespace
}  // namespace ballcloth::widgets

namespace ballcloth::widgets {
namespace {

// Every run failure is worded through tr() from its code and numbers (a spin beyond the travel
// through ModelText); untranslated, the words carry the run's numbers.
TEST(DeviceText, EveryRunFailureGoesThroughTr) {
  using Code = device::RunFailureCode;
  const std::vector<device::RunFailure> failures = {
      {Code::kAlreadyStarted},
      {Code::kInvalidParams, 0, 0, 0, "a must be positive"},
      {Code::kBadDuration, -1.0},
      {Code::kFitFailed},
      {Code::kNoPlan, 0, 0, 0, "the input plan is empty"},
      {Code::kPositioningTimeout, 5.0, 1.5, -2.0},
      {Code::kRecording, 0, 0, 0, "disk full"},
      {Code::kTorqueOff},
      {Code::kTorqueOff, 0, 0, 0, "emergency stop: torque off until the stop is cleared"},
      {Code::kStalled, 2.0},
  };
  EXPECT_TRUE(DeviceText::runFailure({}).isEmpty());
  EXPECT_EQ(DeviceText::runFailure(failures[5]),
            QStringLiteral("The fingertips did not reach the start position (1.5, -2.0) mm "
                           "within 5 s."));
  Translated ja;
  for (const device::RunFailure& f : failures) {
    EXPECT_TRUE(DeviceText::runFailure(f).startsWith(QStringLiteral("訳")))
        << static_cast<int>(f.code) << ": " << DeviceText::runFailure(f).toStdString();
  }
  // The torque-off cause is the hand's message, translated as such.
  EXPECT_TRUE(DeviceText::runFailure(failures[8])
                  .endsWith(QStringLiteral("訳emergency stop: torque off until the stop is cleared")));
}

// A sweep's failure names its run and words why through tr(); a failed run's own failure is
// worded by runFailure(), and the CLI's English (detail, message) is not shown.
TEST(DeviceText, EverySweepFailureNamesItsRunAndGoesThroughTr) {
  using Code = device::SweepFailureCode;
  std::vector<device::SweepFailure> failures;
  for (Code code : {Code::kRunFailed, Code::kRunExited, Code::kNotStarted, Code::kBadSummary,
                    Code::kUnscored}) {
    device::SweepFailure f;
    f.code = code;
    f.targetDegPerS = 0.5;
    f.repeat = 3;
    f.closedLoop = code == Code::kRunExited;
    f.exitStatus = 139;
    if (code == Code::kRunFailed) f.run = device::RunFailure(device::RunFailureCode::kStalled, 2.0);
    f.session = "/data/sweep/runs/w0.5-open-3/20261215-050000";
    f.detail = "english detail";
    f.message = "english message";
    failures.push_back(f);
  }
  EXPECT_EQ(
      DeviceText::sweepFailure(failures[0]),
      QStringLiteral("target 0.5 °/s, repeat 3 (open loop): No samples from the hand for 2 s."));
  EXPECT_EQ(
      DeviceText::sweepFailure(failures[1]),
      QStringLiteral("target 0.5 °/s, repeat 3 (closed loop): the run ended with status 139."));
  EXPECT_TRUE(
      DeviceText::sweepFailure(failures[4]).contains(QString::fromStdString(failures[4].session)));
  Translated ja;
  for (const device::SweepFailure& f : failures) {
    const QString text = DeviceText::sweepFailure(f);
    EXPECT_TRUE(text.startsWith(QStringLiteral("訳"))) << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("訳target 0.5 °/s, repeat 3"))) << text.toStdString();
    EXPECT_FALSE(text.contains(QStringLiteral("english"))) << text.toStdString();
  }
  EXPECT_TRUE(DeviceText::sweepFailure(failures[0])
                  .endsWith(QStringLiteral("訳No samples from the hand for 2 s.")));
}

TEST(DeviceText, EveryConnectFailureGoesThroughTrAndNamesItsPort) {
  using Code = device::ConnectFailureCode;
  using device::TransportError;
  std::vector<device::ConnectFailure> failures;
  for (Code code : {Code::kInvalidOptions, Code::kMissingPorts, Code::kSamePort,
                    Code::kServosSilent, Code::kServoSetup, Code::kImuSilent,
                    Code::kNoEquilibrium, Code::kSessionUnreadable}) {
    failures.push_back(device::connectFailure(code, "/dev/ttyUSB7", "english detail"));
  }
  for (TransportError e :
       {TransportError::kNotFound, TransportError::kPermissionDenied, TransportError::kBusy,
        TransportError::kNotSerialDevice, TransportError::kBadSettings, TransportError::kNotOpen,
        TransportError::kDisconnected, TransportError::kIo}) {
    for (device::HandLink link : {device::HandLink::kServoBus, device::HandLink::kImu}) {
      device::TransportStatus opened{e, "english detail"};
      failures.push_back(device::portOpenFailure(link, "/dev/ttyUSB7", opened));
    }
  }
  EXPECT_TRUE(DeviceText::connectFailure({}).isEmpty());
  const QString busy = DeviceText::connectFailure(device::portOpenFailure(
      device::HandLink::kImu, "/dev/rfcomm0", {TransportError::kBusy, "english detail"}));
  EXPECT_TRUE(busy.startsWith(QStringLiteral("IMU on /dev/rfcomm0: /dev/rfcomm0 is busy"))) << busy.toStdString();
  EXPECT_TRUE(busy.contains(QStringLiteral("fuser /dev/rfcomm0"))) << busy.toStdString();
  Translated ja;
  for (const device::ConnectFailure& f : failures) {
    const QString text = DeviceText::connectFailure(f);
    EXPECT_TRUE(text.startsWith(QStringLiteral("訳"))) << static_cast<int>(f.code) << ": "
                                                       << text.toStdString();
    // Only the fixed "needs both ports" text has no port to name; only an option the GUI cannot
    // produce, and a session's reading error, keep the English detail.
    if (f.code != Code::kMissingPorts && f.code != Code::kInvalidOptions &&
        f.code != Code::kNoEquilibrium) {
      EXPECT_TRUE(text.contains(QStringLiteral("/dev/ttyUSB7"))) << text.toStdString();
    }
    const bool keepsDetail = f.code == Code::kInvalidOptions || f.code == Code::kSessionUnreadable;
    EXPECT_EQ(text.contains(QStringLiteral("english detail")), keepsDetail) << text.toStdString();
  }
}

}  // namespace
}  // namespace ballcloth::widgets
