// What a session records about the hand it ran on: the ports or the simulation's options
// (SessionPorts) and the serial hand's fingertip calibration. The GUI and the CLI both fill it
// here from the options they created the hand with, so their sessions say the same things.
#pragma once

#include <optional>
#include <string>

#include "device/dynamixel/fingertip_calibration.h"
#include "device/hand/hand_factory.h"
#include "device/recording/session_manifest.h"

namespace ballcloth::device {

struct HandRecord {
  SessionPorts ports;
  std::optional<dxl::FingertipCalibration> calibration;  // the serial hand's only
  std::optional<ImuCorrection> imuCorrection;            // the serial hand's, when it corrects
};

// description: the hand's own words (Hand::describe()), kept for a person reading session.json.
HandRecord handRecord(const HandOptions& options, const std::string& description);

}  // namespace ballcloth::device
