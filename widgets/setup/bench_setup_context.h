// What the pages of the bench set-up flow share while a person brings a bench up: the ports and
// bauds found, the servo IDs, the fingertip calibration and the IMU's corrections. Each page reads
// what earlier pages found and writes what it finds; the last page saves it all as a bench profile.
// A page opened on its own later starts from the values of the profile in use.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>

#include "device/dynamixel/fingertip_calibration.h"

namespace ballcloth::widgets {

struct BenchSetupContext {
  std::string servoPort;  // device path, e.g. /dev/ttyUSB0
  std::string servoPortSerial;  // USB serial number of the adapter, when it has one
  int servoBaud = 57600;
  std::string imuPort;
  std::string imuPortSerial;
  int imuBaud = 0;  // 0: not yet detected
  double imuRateHz = 50.0;
  device::dxl::FingertipCalibration calibration;  // servo IDs, zero ticks, signs, mm per tick
  Eigen::Vector3d gyroBiasDps{0, 0, 0};           // subtracted from every gyro sample
  Eigen::Vector3d mountingOffsetDeg{0, 0, 0};     // roll, pitch of the IMU in the ball at rest; yaw 0
};

}  // namespace ballcloth::widgets
