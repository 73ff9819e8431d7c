#include "device/hand/hand_factory.h"

#include <stdexcept>

#include "device/hand/replay_hand.h"
#include "device/hand/serial_hand.h"
#include "device/hand/simulated_hand.h"
#include "device/recording/session_reader.h"

namespace ballcloth::device {

namespace {

HandCreation createSimulated(const HandOptions& options) {
  SimulatedHandOptions sim = options.simulated;
  sim.params = options.params;
  sim.safety = options.safety;
  if (auto error = validate(sim)) return {nullptr, *error};
  return {std::make_unique<SimulatedHand>(sim), {}};
}

HandCreation createSerial(const HandOptions& options) {
  if (options.serial.servoPort.empty() || options.serial.imuPort.empty()) {
    return {nullptr,
            "the serial hand needs both ports: --servo-port (the Dynamixel bus adapter) and "
            "--imu-port (the IMU's serial or Bluetooth port)"};
  }
  SerialHandOptions serial;
  serial.ports = options.serial;
  serial.calibration = options.calibration;
  serial.imuCorrection = options.imuCorrection;
  serial.safety = options.safety;
  // Checks the safety limits and the calibration too.
  if (auto error = validate(serial)) return {nullptr, *error};
  return {std::make_unique<SerialHand>(std::move(serial)), {}};
}

HandCreation createReplay(const HandOptions& options) {
  RecordedSession session = readSession(options.replayDir);
  if (!session.ok) return {nullptr, session.error};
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
  return {nullptr, "unknown hand kind"};
}

}  // namespace ballcloth::device
