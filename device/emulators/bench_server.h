// The bench of ballcloth-sim on two pseudo-terminals: the servo bus (DynamixelBusSim, servos 1 and
// 2 unless told otherwise; the first two IDs are the fingers the ball rests on) on one, the IMU
// (WitmotionImuSim) on the other, both advanced on the wall clock by one single-threaded loop, so
// the IMU's ball always sees the servos' present positions of the same instant. The loop waits with
// ppoll() for whichever comes first, host bytes or the next IMU frame set, so frames leave within a
// fraction of a millisecond of their due time.
//
// The IMU talks at its own baud rate (WitmotionImuSim::baud(), changed by the host's baud command
// and save): while the host's end of the pty is set to another rate, the host gets noise instead of
// frames and its commands are lost, as on a real UART.
//
// The servos hear the host only at their own baud: before each chunk of host bytes the bench reads
// the rate the client set on its side of the pty (PseudoTerminal::clientBaud()). Each status packet
// leaves after its servo's Return Delay Time (BusReply::delayS), held in a queue the loop drains.
//
// Clients may come and go: while nobody has a port open its output is dropped (PseudoTerminal), the
// servos keep their state, and the next client finds the bench where the last one left it.
#pragma once

#include <atomic>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "device/dynamixel/fingertip_calibration.h"
#include "device/emulators/dynamixel_bus_sim.h"
#include "device/emulators/pseudo_terminal.h"
#include "device/emulators/witmotion_imu_sim.h"
#include "device/simulation/ball_simulator.h"
#include "device/simulation/bench_model.h"
#include "model/params.h"

namespace ballcloth::device {

struct BenchOptions {
  std::string servoLink;
  std::string imuLink;
  double imuRateHz = 50.0;
  int imuBaud = 115200;                          // the IMU's UART rate at power-up
  Eigen::Vector2d imuMountingTiltDeg{0.0, 0.0};  // roll, pitch of the sensor in the ball
  model::Params params;
  ImuModel imu;
  // The bench's own a, A, R and its plant (for the ball) and the servos' lag and backlash; the rest
  // of the bench model is in imu and imuRateHz (applyToImu(), device/simulation/bench_model.h).
  BenchModel bench;
  dxl::FingertipCalibration calibration;     // maps servo ticks to fingertip heights for the ball
  std::vector<std::uint8_t> servoIds{1, 2};  // a repeated ID puts two servos on one ID
  int servoBaud = 57600;                     // what every servo listens at when the bench starts
};

struct BenchCounters {
  BusSimStats bus;
  dxl::ParserStats busParser;
  ImuSimStats imu;
  std::uint64_t droppedImuFrameSets = 0;  // due while no client had the IMU port open
};

class BenchServer {
 public:
  // Creates both pseudo-terminals and their links. nullptr and *error on failure (bad options, a
  // link path that cannot be used).
  static std::unique_ptr<BenchServer> create(const BenchOptions& options, std::string* error);

  // Serves both ports until stop is true (checked at least every 10 ms) or the plant breaks.
  void run(const std::atomic<bool>& stop);
  // Why the ball's plant cannot go on (a physics step that blew up), empty while it can.
  std::string plantFailure() const;

  const PseudoTerminal& servoPort() const { return *servoPty_; }
  const PseudoTerminal& imuPort() const { return *imuPty_; }
  BenchCounters counters() const;

 private:
  BenchServer(std::unique_ptr<PseudoTerminal> servo, std::unique_ptr<PseudoTerminal> imu,
              DynamixelBusSim bus, WitmotionImuSim imuSim);
  void advanceTo(double nowS);
  void serveServoInput();
  void serveImuInput();
  // Where the fingertips are, in ticks, for the ball (behind Present Position by the backlash).
  std::array<std::int32_t, 2> fingertipTicks() const;
  bool imuBaudMatches() const;
  void sendDueReplies();
  double timeToNextReplyS() const;

  std::unique_ptr<PseudoTerminal> servoPty_;
  std::unique_ptr<PseudoTerminal> imuPty_;
  DynamixelBusSim bus_;
  WitmotionImuSim imuSim_;
  std::array<std::uint8_t, 2> fingerIds_{1, 2};
  double clockS_ = 0.0;
  double lastServoByteS_ = 0.0;
  std::atomic<std::uint64_t> droppedImuFrameSets_{0};
  std::vector<std::uint8_t> frames_;
  std::mt19937 noise_{12345};
  struct QueuedReply {
    double dueS;
    dxl::Bytes bytes;
  };
  std::vector<QueuedReply> replies_;  // status packets waiting for their return delay, by due time
};

}  // namespace ballcloth::device
