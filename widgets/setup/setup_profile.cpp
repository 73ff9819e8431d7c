#include "widgets/setup/setup_profile.h"

namespace ballcloth::widgets {

device::BenchProfile profileFromContext(const BenchSetupContext& c, device::BenchProfile base) {
  base.servo = device::ProfilePort{c.servoPort, c.servoPortSerial, c.servoBaud};
  device::ProfileImu imu = base.imu.value_or(device::ProfileImu{});
  imu.port = device::ProfilePort{c.imuPort, c.imuPortSerial, c.imuBaud};
  imu.rateHz = static_cast<int>(c.imuRateHz);
  imu.correction.gyroBiasDps = c.gyroBiasDps;
  imu.correction.mountRollDeg = c.mountingOffsetDeg.x();
  imu.correction.mountPitchDeg = c.mountingOffsetDeg.y();
  base.imu = imu;
  base.calibration = c.calibration;
  return base;
}

BenchSetupContext contextFromProfile(const device::BenchProfile& p) {
  BenchSetupContext c;
  if (p.servo) {
    c.servoPort = p.servo->path;
    c.servoPortSerial = p.servo->usbSerial;
    if (p.servo->baud != 0) c.servoBaud = p.servo->baud;
  }
  if (p.imu) {
    c.imuPort = p.imu->port.path;
    c.imuPortSerial = p.imu->port.usbSerial;
    c.imuBaud = p.imu->port.baud;
    if (p.imu->rateHz != 0) c.imuRateHz = p.imu->rateHz;
    c.gyroBiasDps = p.imu->correction.gyroBiasDps;
    c.mountingOffsetDeg = {p.imu->correction.mountRollDeg, p.imu->correction.mountPitchDeg, 0.0};
  }
  if (p.calibration) c.calibration = *p.calibration;
  return c;
}

}  // namespace ballcloth::widgets
