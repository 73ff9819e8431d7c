#include "device/run/hand_record.h"

namespace ballcloth::device {

HandRecord handRecord(const HandOptions& options, const std::string& description) {
  HandRecord r;
  r.ports.kind = options.kind;
  r.ports.description = description;
  switch (options.kind) {
    case HandKind::kSerial:
      r.ports.servoPort = options.serial.servoPort;
      r.ports.imuPort = options.serial.imuPort;
      r.ports.servoBaud = options.serial.servoBaud;
      r.ports.imuBaud = options.serial.imuBaud;
      r.calibration = options.calibration;
      break;
    case HandKind::kSimulated: {
      SimulatedHandRecord s;
      s.timeScale = options.simulated.timeScale;
      s.bench = benchModelOf(options.simulated);
      s.seed = options.simulated.imu.seed;
      r.ports.simulated = s;
      break;
    }
    case HandKind::kReplay:
      r.ports.replayDir = options.replayDir.string();
      break;
  }
  return r;
}

}  // namespace ballcloth::device
