// The gyro's white noise as a run measures it from its own samples, and what that noise does to
// the rotation a cycle integrates (docs/model.md section 12.2).
//
// The ball's motion is slow against the IMU rate, so the third difference of consecutive, equally
// spaced gyro readings,
//
//     d_i = g_{i+3} - 3 g_{i+2} + 3 g_{i+1} - g_i,
//
// holds almost nothing of the motion (a sinusoid of frequency f shrinks by (2 pi f dt)^3) and
// 1 + 9 + 9 + 1 = 20 times the variance of the white noise. Per axis, the median of |d| gives the
// scale s = median|d| / 0.6745 (the standard deviation of a normal d); the differences beyond 5 s
// (the few kinks a backlash or a lost sample make) are left out and
//
//     sigma^2 = mean(d^2 over the rest) / 20
//
// (a mean, not the median itself, so that the rounding's uniform error counts at its own
// variance); the three axes are pooled as their RMS. What motion is left can only raise the figure.
// The sample interval is the median of the intervals seen; a run of readings whose intervals differ
// by more than 10 % starts the difference chain again.
//
// The rotation a cycle of length T integrates from white noise sigma held over each sample
// interval dt is a sum of T / dt independent steps of sigma dt, so its standard deviation is
//
//     sigma_rot = sqrt(sigma^2 + q^2 / 12) sqrt(T dt)
//
// where q = 2000 / 32768 deg/s is the WitMotion gyro's resolution: its rounding error, uniform
// over one step, is white too once the signal moves by more than q between readings. The measured
// sigma holds that rounding already, so it is counted twice at worst, which makes the floor
// higher, never lower. Constant memory: the last kKeptDifferences differences per axis.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

namespace ballcloth::device {

// The WitMotion gyro's resolution: full scale 2000 deg/s over the int16 range.
inline constexpr double kGyroResolutionDps = 2000.0 / 32768.0;

struct GyroNoise {
  double sigmaDps = 0.0;         // white noise per axis, 1 sigma, deg/s
  double sampleIntervalS = 0.0;  // dt between readings, s; 0: not known yet

  bool known() const { return sampleIntervalS > 0.0; }
  // 1 sigma of the rotation the noise and the rounding integrate to over durationS, deg.
  double rotationSigmaDeg(double durationS) const;
};

class GyroNoiseMeter {
 public:
  static constexpr int kKeptDifferences = 2048;
  static constexpr int kMinDifferences = 20;  // fewer: not known

  // One reading at time tS (s) of the body-frame gyro (deg/s). Readings that do not go forward in
  // time are ignored.
  void add(double tS, const Eigen::Vector3d& gyroDps);
  // The estimate so far; not known() before kMinDifferences differences.
  GyroNoise noise() const;

 private:
  struct Reading {
    double tS;
    Eigen::Vector3d gyroDps;
  };
  std::vector<Reading> chain_;                      // up to four equally spaced readings
  std::array<std::vector<double>, 3> differences_;  // |d| per axis, a ring of kKeptDifferences
  std::size_t next_ = 0;
  std::vector<double> intervals_;  // a ring too
  std::size_t nextInterval_ = 0;
};

}  // namespace ballcloth::device
