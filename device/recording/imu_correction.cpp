#include "device/recording/imu_correction.h"

#include <cmath>
#include <numbers>

#include "model/orientation.h"

namespace ballcloth::device {

bool ImuCorrection::isIdentity() const {
  return gyroBiasDps.isZero(0.0) && mountRollDeg == 0.0 && mountPitchDeg == 0.0;
}

Eigen::Quaterniond ImuCorrection::mounting() const {
  constexpr double kRad = std::numbers::pi / 180.0;
  return model::quaternionFromRollPitchYaw(Eigen::Vector3d(mountRollDeg, mountPitchDeg, 0.0) *
                                           kRad);
}

std::optional<std::string> validate(const ImuCorrection& c) {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(c.gyroBiasDps[i]) || std::abs(c.gyroBiasDps[i]) >= 2000.0) {
      return "gyro_bias_dps: each axis must be a number below 2000 deg/s";
    }
  }
  if (!std::isfinite(c.mountRollDeg) || std::abs(c.mountRollDeg) > 90.0) {
    return "mount_roll_deg: must be a number within -90..90 deg";
  }
  if (!std::isfinite(c.mountPitchDeg) || std::abs(c.mountPitchDeg) > 90.0) {
    return "mount_pitch_deg: must be a number within -90..90 deg";
  }
  return std::nullopt;
}

void applyImuCorrection(const ImuCorrection& c, Sample& s) {
  s.gyroRawDps = s.gyroDps;
  s.accRawG = s.accG;
  s.hasRawImu = true;
  const Eigen::Quaterniond toBall = c.mounting();
  s.gyroDps = toBall * (s.gyroRawDps - c.gyroBiasDps);
  s.accG = toBall * s.accRawG;
}

ImuCorrection withBallFrameGyroBias(const ImuCorrection& c, const Eigen::Vector3d& ballBiasDps) {
  ImuCorrection r = c;
  r.gyroBiasDps = c.gyroBiasDps + c.mounting().conjugate() * ballBiasDps;
  return r;
}

}  // namespace ballcloth::device
