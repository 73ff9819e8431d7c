// The device layer's texts that the GUI shows, in the operator's language. A Hand describes itself
// in English for the CLI and session.json (Hand::describe()); the GUI words the same facts, taken
// from the options it created the hand with, through tr(), so a translated UI (--lang ja) shows no
// English in the status bar or the connection panel. Messages the device layer reports as fixed
// texts (device/hand/safety_limits.h) are matched and translated here too; any other English
// message passes through unchanged.
#pragma once

#include <QCoreApplication>
#include <QString>
#include <optional>
#include <string>

#include "device/dynamixel/fingertip_calibration.h"
#include "device/hand/bench_profile.h"
#include "device/hand/connect_failure.h"
#include "device/hand/hand_factory.h"
#include "device/run/run_failure.h"

namespace ballcloth::widgets {

class DeviceText {
  Q_DECLARE_TR_FUNCTIONS(ballcloth::widgets::DeviceText)

 public:
  // "simulated hand (a 75 mm, ...)", "serial hand: servos on P, IMU on P", "replay of DIR (N
  // samples)"; replaySamples: the session's sample count, when the hand is a replay.
  static QString handDescription(const device::HandOptions& options,
                                 std::optional<long> replaySamples = std::nullopt);
  // A hand's status message for the status bar: the fixed ones translated, others as they are.
  static QString handMessage(const std::string& message);
  // Why a run failed (RunController::failure()), worded from its code and numbers; the lower
  // layer's detail where it has one goes through handMessage() (a torque-off cause) or, for a fit
  // or a spin beyond the travel, ModelText.
  static QString runFailure(const device::RunFailure& failure);
  // Why a hand could not be made or connected (device/hand/connect_failure.h), with the port and
  // what to do; an option the GUI's fields cannot produce keeps its English detail.
  static QString connectFailure(const device::ConnectFailure& failure);
  // What is wrong with a fingertip calibration or its file, naming the finger and the field.
  static QString calibrationProblem(const device::dxl::CalibrationProblem& problem);
  // What is wrong with a bench profile file (device/hand/bench_profile.h), naming the field and
  // the value found; the file itself is the caller's to name.
  static QString benchProfileProblem(const device::ProfileProblem& problem);
  // The note for a profile read from a fingertip calibration file
  // (ProfileLoad::fromCalibrationFile).
  static QString profileFromCalibrationNote();
  // Why a port did not open or went away, and what to do, e.g. "/dev/ttyUSB0 is busy: ...".
  static QString transportError(device::TransportError error, const QString& port);
};

}  // namespace ballcloth::widgets
