// The IMU side of ballcloth-sim: a WitMotion 6-axis sensor (WT61 / JY61 standard protocol,
// docs/hardware.md 6, 9) inside the simulated ball. Every output period it moves the ball model
// (BallSimulator on the bench model's plant, bench_plant.h: the quasi-static ball with the
// efficiencies of ImuModel, or the physics bench; with ImuModel's noise and bias) to the fingertip
// heights that the emulated servos' present positions give through
// the fingertip calibration, and emits one frame set 0x51 (acceleration), 0x52 (angular velocity),
// 0x53 (angles), in that order, as the sensor does.
//
// It also listens as the sensor does (docs/hardware.md section 6.4): a write is taken only while
// unlocked (FF AA 69 88 B5, valid 10 s) and refused (ignored, counted) otherwise. FF AA 03 <rate>
// 00 changes the output rate (10, 50, 100 or 200 Hz codes of wit::OutputRate) at once; FF AA 04
// <code> 00 sets the baud rate, which takes effect at the next save (FF AA 00 00 00), as the sensor
// switches its UART only then; other registers are accepted and ignored, and garbage is skipped.
// Whoever carries the bytes (BenchServer, the tests' EmulatedImu) compares baud() with the host's
// line rate and passes noise instead of frames when they differ. Pure: time only advances through
// advance().
//
// The readings are the simulated sensor's (BallSimulator: the gyro, accelerometer and on-board
// fusion's angles of a WitMotion, already on the frames' resolution). A mounting tilt turns the
// sensor in the ball: every reading (gyro with its bias, accelerometer, angles) is reported in the
// tilted sensor frame, so the accelerometer at rest shows the tilt.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "device/dynamixel/fingertip_calibration.h"
#include "device/simulation/ball_simulator.h"
#include "device/simulation/bench_model.h"
#include "model/params.h"

namespace ballcloth::device {

struct ImuSimStats {
  std::uint64_t frameSets = 0;
  std::uint64_t modelFailures = 0;  // periods where the model had no equilibrium (ball held)
  std::uint64_t commands = 0;       // configuration commands recognised
  std::uint64_t refusedWrites = 0;  // register writes while locked (ignored)
  std::uint64_t saves = 0;          // saves taken
};

class WitmotionImuSim {
 public:
  // Throws std::invalid_argument for bad params or IMU model, a rate outside (0, 1000] Hz, an
  // invalid calibration, or a plant of bench that cannot start (makeBenchPlant()). Once the plant
  // breaks (ball().broken()) no frame follows.
  WitmotionImuSim(const model::Params& params, const ImuModel& imu, double rateHz,
                  const dxl::FingertipCalibration& calibration = {}, const BenchModel& bench = {});

  // Advances by dtS with the servos at presentTicks (finger 1, finger 2) and appends the frame sets
  // that fall due to out. The ball model is stepped once per output period.
  void advance(double dtS, const std::array<std::int32_t, 2>& presentTicks,
               std::vector<std::uint8_t>& out);
  // Time until the next frame set is due, s.
  double timeToNextFrameS() const { return nextFrameS_ - tS_; }

  // Bytes received from the host (configuration commands).
  void feed(std::span<const std::uint8_t> bytes);

  double rateHz() const { return rateHz_; }
  // The UART rate the sensor talks at now; 115200 until set (the old JY61's default).
  int baud() const { return baud_; }
  // The rate it powers up at (as if saved before).
  void setBaud(int baud) { baud_ = baud; }
  // Turns the sensor in the ball by roll then pitch (deg; Z-Y-X convention of
  // model::quaternionFromRollPitchYaw): readings are then in the sensor's frame, and its fusion
  // starts again from the true pose.
  void setMountingTiltDeg(double rollDeg, double pitchDeg);
  const BallSimulator& ball() const { return ball_; }
  const ImuSimStats& stats() const { return stats_; }

 private:
  void emitFrameSet(const std::array<std::int32_t, 2>& presentTicks,
                    std::vector<std::uint8_t>& out);
  void applyCommand(std::uint8_t reg, std::uint8_t lo, std::uint8_t hi);

  BallSimulator ball_;
  dxl::FingertipCalibration calibration_;
  double rateHz_;
  double tS_ = 0.0;
  double nextFrameS_ = 0.0;
  double lastStepS_ = 0.0;
  double unlockedUntilS_ = -1.0;
  int baud_ = 115200;
  int pendingBaud_ = 0;  // written, not yet saved
  std::vector<std::uint8_t> input_;
  ImuSimStats stats_;
};

}  // namespace ballcloth::device
