// The IMU at rest (docs/hardware.md section 6.6): from the readings of a ball that is not touched, the gyro
// bias (mean rate and its standard deviation per axis) and the mounting tilt of the sensor in the
// ball (the accelerometer's roll and pitch against gravity). A measurement is refused, with a message
// that says which, when the ball moved (a reading far from the mean rate, or gravity turning in the
// sensor frame) or when the readings stopped (a gap longer than the limit, at the start, in the
// middle or at the end of the window). Pure; the times are the caller's.
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>

namespace ballcloth::device::wit {

struct RestReading {
  double tS = 0.0;
  Eigen::Vector3d gyroDps{0, 0, 0};
  Eigen::Vector3d accG{0, 0, 0};
};

struct RestLimits {
  // A reading further than this from the mean rate, on any axis: the ball was turned. A WT61 at rest
  // scatters by about 0.05 deg/s; touching the ball or moving a fingertip turns it by tens.
  double maxGyroDeviationDps = 2.0;
  // Gravity turning by more than this in the sensor frame: the ball was tilted.
  double maxTiltChangeDeg = 1.0;
  // Silence longer than this: the IMU stopped sending.
  double maxGapS = 0.5;
  int minReadings = 10;
};

// Roll and pitch of the sensor against gravity, deg (Z-Y-X, as the IMU's own angles: the
// accelerometer at rest reads (-sin p, sin r cos p, cos r cos p) g).
struct Tilt {
  double rollDeg = 0.0;
  double pitchDeg = 0.0;
};
Tilt tiltFromGravity(const Eigen::Vector3d& accG);

// Why a rest measurement was refused, for front ends that word it themselves.
enum class RestProblem {
  kNone,
  kStopped,  // value: the silence, s
  kTooFew,   // value: the readings that came
  kMoved,    // value: the worst gyro deviation (deg/s) or gravity's turn (deg)
};

struct RestResult {
  Eigen::Vector3d biasDps{0, 0, 0};  // mean gyro
  Eigen::Vector3d stdDps{0, 0, 0};   // sample standard deviation per axis
  Eigen::Vector3d meanAccG{0, 0, 0};
  Tilt tilt;
  int samples = 0;
  std::string error;  // why the measurement is refused (English); empty when it is good
  RestProblem problem = RestProblem::kNone;
  double problemValue = 0.0;
  bool ok() const { return error.empty(); }
};

// Judges the readings of the window [startS, endS] (in time order).
RestResult analyseRest(std::span<const RestReading> readings, double startS, double endS,
                       const RestLimits& limits = {});

}  // namespace ballcloth::device::wit
