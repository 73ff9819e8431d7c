// Makes the Hand that a set of options asks for, so the CLI and the GUI never name a concrete hand:
//   simulated  -> SimulatedHand (the default)
//   serial     -> SerialHand over servoPort + imuPort (device/hand/serial_hand.h; hand_factory.cpp
//                 is the one place that constructs it)
//   replay     -> ReplayHand of the session folder replayDir
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "device/dynamixel/fingertip_calibration.h"
#include "device/hand/hand.h"
#include "device/hand/safety_limits.h"
#include "device/hand/simulated_hand_options.h"
#include "device/recording/imu_correction.h"

namespace ballcloth::device {

struct SerialHandPorts {
  std::string servoPort;  // e.g. /dev/ttyUSB0, or a pty symlink made by ballcloth-sim
  std::string imuPort;
  int servoBaud = 57600;  // Dynamixel default
  int imuBaud = 0;        // 0 = auto-detect over the common WitMotion rates
};

struct HandOptions {
  HandKind kind = HandKind::kSimulated;
  SimulatedHandOptions simulated;   // kind == kSimulated (its safety field is replaced by safety)
  SerialHandPorts serial;           // kind == kSerial
  dxl::FingertipCalibration calibration;  // kind == kSerial: ticks <-> mm per finger
  ImuCorrection imuCorrection;            // kind == kSerial: gyro bias and mounting tilt
  std::filesystem::path replayDir;  // kind == kReplay
  model::Params params;             // the bench geometry (also copied into the simulated options)
  SafetyConfig safety;
};

struct HandCreation {
  std::unique_ptr<Hand> hand;  // null on error
  ConnectFailure failure;      // why not: which option is wrong and what to do (message: English)
};

// Does not connect the hand.
HandCreation createHand(const HandOptions& options);

}  // namespace ballcloth::device
