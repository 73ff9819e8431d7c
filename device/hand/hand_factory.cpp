#include "device/hand/hand_factory.h"

#include <stdexcept>

#include "device/hand/replay_hand.h"
#include "device/hand/serial_hand.h"
#include "device/hand/simulated_hand.h"
#include "device/recording/session_reader.h"

namespace ballcloth::device {

namespace {

HandCreation invalid(std::string message) {
  return {nullptr, connectFailure(ConnectFailureCode::kInvalidOptions, {}, std::move(message))};
}

HandCreation createSimulated(const HandOptions& options) {
  SimulatedHandOptions sim = options.simulated;
  sim.params = options.params;
  sim.safety = options.safety;
  if (auto error = validate(sim)) return invalid(*error);
  return {std::make_unique<SimulatedHand>(sim), {}};
}

HandCreation createSerial(const HandOptions& options) {
  if (options.serial.servoPort.empty() || options.serial.imuPort.empty()) {
    return {nullptr,
            connectFailure(ConnectFailureCode::kMissingPorts, {},
                           "the serial hand needs both ports: --servo-port (the Dynamixel bus "
                           "adapter) and --imu-port (the IMU's serial or Bluetooth port)")};
  }
  if (options.serial.servoPort == options.serial.imuPort) {
    return {nullptr, connectFailure(ConnectFailureCode::kSamePort, options.serial.servoPort,
                                    "the servo and IMU ports are the same path (" +
                                        options.serial.servoPort + ")")};
  }
  SerialHandOptions serial;
  serial.ports = options.serial;
  serial.calibration = options.calibration;
  serial.imuCorrection = options.imuCorrection;
  serial.safety = options.safety;
  // Checks the safety limits and the calibration too.
  if (auto error = validate(serial)) return invalid(*error);
  return {std::make_unique<SerialHand>(std::move(serial)), {}};
}

HandCreation createReplay(const HandOptions& options) {
  RecordedSession session = readSession(options.replayDir);
  if (!session.ok) {
    return {nullptr, connectFailure(ConnectFailureCode::kSessionUnreadable,
                                    options.replayDir.string(), session.error)};
  }
  return {std::make_unique<ReplayHand>(std::move(session)), {}};
}

}  // namespace

HandCreation createHand(const HandOptions& options) {
  switch (options.kind) {
    case HandKind::kSimulated:
      return createSimulated(options);
    case HandKind::kSerial:
      return createSerial(options);
    case HandKind::kReplay:
      return createReplay(options);
  }
  return invalid("unknown hand kind");
}

}  // namespace ballcloth::device
