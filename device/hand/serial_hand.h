// SerialHand: the real bench hand over two serial links (docs/hardware.md): the Dynamixel bus with
// the two fingertip servos (dxl::BusClient + dxl::FingertipServos + calibration) and the WitMotion
// IMU inside the ball (Transport + wit::FrameParser). The same class drives ballcloth-sim's
// pseudo-terminals; it cannot tell them from the bench.
//
// Two threads:
//   - the IMU reader turns every frame set (ImuFrameAssembler) into one Sample, stamped on arrival
//     with hand time and carrying the latest servo positions and the latest command;
//   - the servo loop, at servoRateHz (default 100 Hz): evaluates the target (fixed or
//     TargetFunction at hand time), passes it through SafetyLimits (travel, speed, e-stop, command
//     and IMU watchdogs), sends both goals in one SYNC WRITE and reads both positions in one SYNC
//     READ; it switches torque as the safety layer decides.
// Each link is watched: a transport error, or silence (IMU: no valid frame for imuTimeoutS, or 2.5
// output periods at low rates; servos: no valid reply for servoTimeoutS), marks it kLost in
// HandStatus with a message, closes it and retries opening every reconnectIntervalS; a link that
// comes back is kUp again. Losing either link latches the torque off (the servo link: because the
// hand no longer knows what the servos do); the operator turns it back on with setTorque(true).
//
// Files: this class's lifecycle, commands and status in serial_hand.cpp, its two threads in
// serial_hand_servo_loop.cpp and serial_hand_imu_loop.cpp, the links they drive in
// serial_servo_link.h and serial_imu_link.h.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

#include "device/dynamixel/fingertip_calibration.h"
#include "device/hand/hand.h"
#include "device/hand/hand_factory.h"
#include "device/hand/hand_targets.h"
#include "device/hand/safety_limits.h"
#include "device/transport/transport.h"

namespace ballcloth::device {

class SerialServoLink;
class SerialImuLink;

struct SerialHandOptions {
  SerialHandPorts ports;
  SafetyConfig safety;
  dxl::FingertipCalibration calibration;
  double servoRateHz = 100.0;
  // Silence that counts as a lost link; both stay under the watchdog's 200 ms. The IMU gets more
  // slack: a Bluetooth SPP link delivers in bursts, a servo answers within a millisecond.
  double imuTimeoutS = 0.15;
  double servoTimeoutS = 0.1;
  double reconnectIntervalS = 0.1;
  bool torqueOnConnect = true;
  // Makes the transport for a port path; makeTransport() (pty or libserialport) by default. Tests
  // substitute fakes.
  std::function<std::unique_ptr<Transport>(const std::string& path)> transportFactory;
};

std::optional<std::string> validate(const SerialHandOptions& o);

class SerialHand : public Hand {
 public:
  // Throws std::invalid_argument when the options do not validate.
  explicit SerialHand(SerialHandOptions options);
  ~SerialHand() override;
  SerialHand(const SerialHand&) = delete;
  SerialHand& operator=(const SerialHand&) = delete;

  HandKind kind() const override { return HandKind::kSerial; }
  std::string describe() const override;

  // Opens both ports, pings the servos and programs their position limits to the travel limits,
  // then starts both threads. Fails (and leaves nothing running) when either device does not
  // answer; once connected, later losses are handled by reconnecting.
  std::string connect() override;
  void disconnect() override;

  void setTargets(const Eigen::Vector2d& zMm) override;
  void setTargetFunction(TargetFunction f) override;
  void setTorque(bool on) override;
  void emergencyStop() override;
  void clearEmergencyStop() override;

  HandStatus status() const override;
  std::size_t takeSamples(std::vector<Sample>& out) override;

  // Hand time, s since connect().
  double timeS() const;
  // The IMU baud in use (auto-detected when SerialHandPorts::imuBaud is 0).
  int imuBaud() const { return imuBaud_.load(); }

 private:
  // "servo bus on /dev/ttyUSB0: <detail>".
  static std::string portMessage(const char* what, const std::string& path,
                                 const std::string& detail);
  void servoLoop();
  void imuLoop();
  void servoTick(double nowS);
  void noteLoss(LinkState& state, const std::string& message, double nowS);
  double sampleIntervalS() const;

  SerialHandOptions options_;
  std::chrono::steady_clock::time_point epoch_;
  std::unique_ptr<SerialServoLink> servo_;
  std::unique_ptr<SerialImuLink> imu_;
  std::thread servoThread_;
  std::thread imuThread_;
  std::atomic<bool> stop_{false};
  std::atomic<int> imuBaud_{0};

  mutable std::mutex mutex_;
  std::condition_variable wake_;  // servo loop: e-stop and torque requests act at once
  // Guarded by mutex_.
  SafetyLimits safety_;
  HandTargets targets_;
  Eigen::Vector2d lastCmdMm_{0, 0};
  Eigen::Vector2d lastPresentMm_{0, 0};
  bool servoTorqueOn_ = false;  // what the servos were last told (and acknowledged)
  bool torqueRequestPending_ = false;
  HandStatus status_;
  std::deque<Sample> queue_;
  std::deque<double> recentSampleS_;
  double lastSampleS_ = -1.0;
  bool connected_ = false;
};

}  // namespace ballcloth::device
