// SerialHand: the real bench hand over two serial links (docs/hardware.md): the Dynamixel bus with
// the two fingertip servos (dxl::BusClient + dxl::FingertipServos + calibration) and the WitMotion
// IMU inside the ball (Transport + wit::FrameParser). The same class drives ballcloth-sim's
// pseudo-terminals; it cannot tell them from the bench.
//
// Two threads:
//   - the IMU reader turns every frame set (ImuFrameAssembler) into one Sample, dated in hand time
//     on the sensor's clock (ImuSampleClock: never after its arrival, one output period after the
//     previous set unless it came later) and carrying the latest servo positions and command;
//   - the servo loop, at servoRateHz (default 100 Hz): evaluates the target (fixed or
//     TargetFunction at hand time), passes it through SafetyLimits (travel, speed, e-stop, command
//     and IMU watchdogs), sends both goals in one SYNC WRITE and reads both positions in one SYNC
//     READ; it switches torque as the safety layer decides.
// Each link is watched: a transport error, or silence (IMU: no valid frame for imuTimeoutS, or 2.5
// output periods at low rates; servos: no valid reply for servoTimeoutS), marks it kLost in
// HandStatus with a message, closes it and retries opening every reconnectIntervalS; a link that
// comes back is kUp again. Losing the servo link latches the torque off (the hand no longer knows
// what the servos do), and so does losing the IMU when SafetyConfig::requireImu; the operator turns
// it back on with setTorque(true).
// HandStatus::torqueOffCause names the watchdog or fault and the silence it measured.
//
// Late replies are not lost links. Pseudo-terminals and USB serial adapters pass bytes through the
// kernel's tty work queue, which disk writeback can hold up for tens of milliseconds; a servo
// exchange that fails puts the link in doubt (kConnecting) with the torque still on. What makes
// that safe is the servos' own Bus Watchdog (busWatchdogS, armed at every connect): a servo that
// hears nothing from the host for that long stops by itself. So a reply that comes back after a
// silence tells the two cases apart: the servos' watchdog did not fire (the host's instructions
// kept arriving, only late: carry on) or it fired (the servos stopped: the torque is cut and the
// cause says so). The servo thread checks the register after every doubtful spell and once a
// second. Nothing on either thread touches the disk or logs.
//
// Files: this class's lifecycle, commands and status in serial_hand.cpp, its two threads in
// serial_hand_servo_loop.cpp and serial_hand_imu_loop.cpp, the links they drive in
// serial_servo_link.h and serial_imu_link.h.
//
// Time: hand time, the pacing of both threads, the bus client's reply timeouts and both link
// watches run on SerialHandOptions::clock (the steady clock unless a test injects a
// ManualClock). Every wait of the two threads goes through it (a transport read waits on it
// too when the transport is a test's in-memory one), and nothing but the caller's own requests
// wakes them early, so a test that owns the clock decides what each thread sees. Only the 200 ms
// a torque request waits for the servo thread is the caller's wall-clock bound.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

#include "device/common/clock.h"
#include "device/dynamixel/fingertip_calibration.h"
#include "device/hand/hand.h"
#include "device/hand/hand_factory.h"
#include "device/hand/hand_targets.h"
#include "device/hand/imu_sample_clock.h"
#include "device/hand/rate_meter.h"
#include "device/hand/safety_limits.h"
#include "device/hand/sample_queue.h"
#include "device/recording/imu_correction.h"
#include "device/transport/transport.h"

namespace ballcloth::device {

class SerialServoLink;
class SerialImuLink;

struct SerialHandOptions {
  SerialHandPorts ports;
  SafetyConfig safety;
  dxl::FingertipCalibration calibration;
  // Taken off every IMU sample (the raw readings stay in the sample): imu_correction.h.
  ImuCorrection imuCorrection;
  double servoRateHz = 100.0;
  // Silence that counts as a lost link.
  //
  // Both are long enough to ride out a busy disk: with two fsync'ing dd writers and a tar -czf
  // beside a run, pseudo-terminal replies and IMU frames were measured arriving up to 0.9 s late
  // (p99 60 ms) though nothing was lost. A late link is not a dead one, and a hand that cuts the
  // torque whenever the PC copies files cannot run an experiment.
  //
  // IMU: no valid frame for this long is a lost link, and (with SafetyConfig::requireImu) the
  // torque goes off. This hand watches the IMU here rather than in the safety layer's 200 ms
  // watchdog, which would trip on every late burst; the silence is measured between arrivals either
  // way.
  double imuTimeoutS = 1.0;
  // The servos' Bus Watchdog (XM430 address 98, a multiple of 20 ms up to 2.54 s; 0 leaves it off):
  // they stop by themselves when no instruction reaches them for this long. It is what keeps the
  // bench safe while the host waits out a late reply.
  double busWatchdogS = 1.0;
  // No valid servo reply for this long is a lost link. Longer than busWatchdogS: by then the servos
  // have stopped on their own, so the host can afford to wait out a late reply.
  double servoTimeoutS = 1.5;
  double reconnectIntervalS = 0.1;
  // SCHED_FIFO priority the servo and IMU threads ask for (thread_priority.h), best effort; 0
  // leaves them ordinary threads.
  int realtimePriority = 10;
  bool torqueOnConnect = true;
  // The time the hand runs on; steadyClock() when null.
  std::shared_ptr<Clock> clock;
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
  ConnectFailure connect() override;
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
  // Round trips of the servo loop's SYNC READ (request sent -> both statuses in), over the last
  // kRoundTripWindow exchanges; failed exchanges count with the time they took.
  struct RoundTrips {
    long count = 0;
    double p50Ms = 0.0;
    double p99Ms = 0.0;
    double maxMs = 0.0;
  };
  static constexpr std::size_t kRoundTripWindow = 16384;
  RoundTrips servoRoundTrips() const;

 private:
  // "servo bus on P" / "IMU on P" (linkOnPort(), device/hand/connect_failure.h).
  std::string servoPortName() const {
    return linkOnPort(HandLink::kServoBus, options_.ports.servoPort);
  }
  std::string imuPortName() const { return linkOnPort(HandLink::kImu, options_.ports.imuPort); }
  // What status().message says while a link is in doubt: silent, not yet lost, torque on.
  static std::string doubtMessage(const std::string& portName) {
    return portName + ": replies late; the torque stays on unless the silence lasts";
  }
  void servoLoop();
  void imuLoop();
  void servoTick(double nowS);
  void checkBusWatchdog(double spellS);
  void noteLoss(LinkState& state, const std::string& message);
  void noteRoundTrip(double ms);
  // Whether hand time tS is still ahead, judged on the clock's own time as waitUntilHandTime() does
  // (timeS() < tS can differ from it by a rounding error, and a loop on one that waits on the
  // other would spin).
  bool beforeHandTime(double tS) const { return options_.clock->nowS() < epochS_ + tS; }
  // Waits on the hand's clock until hand time tS, a notification on cv or a spurious wakeup.
  void waitUntilHandTime(std::unique_lock<std::mutex>& lock, std::condition_variable& cv,
                         double tS) {
    options_.clock->waitUntil(lock, cv, epochS_ + tS);
  }

  SerialHandOptions options_;
  double epochS_ = 0.0;  // the clock's time at connect()
  std::unique_ptr<SerialServoLink> servo_;
  std::unique_ptr<SerialImuLink> imu_;
  std::thread servoThread_;
  std::thread imuThread_;
  std::atomic<bool> stop_{false};
  std::atomic<int> imuBaud_{0};

  mutable std::mutex mutex_;
  std::condition_variable wake_;  // torque requests waiting for the servos' confirmation
  // The two threads' waits on the clock. Only the caller's requests (torque, e-stop, disconnect)
  // notify them, never the other thread, so a thread waiting on a manual clock stays asleep until
  // its time comes or it is asked to act.
  std::condition_variable servoWake_;
  std::condition_variable imuWake_;
  // Guarded by mutex_.
  SafetyLimits safety_;
  HandTargets targets_;
  Eigen::Vector2d lastCmdMm_{0, 0};
  Eigen::Vector2d lastPresentMm_{0, 0};
  bool servoTorqueOn_ = false;  // what the servos were last told (and acknowledged)
  bool torqueRequestPending_ = false;
  HandStatus status_;
  SampleQueue queue_;
  RateMeter sampleRate_;
  ImuSampleClock sampleClock_;  // dates the IMU's frame sets
  bool connected_ = false;
  std::vector<double> roundTripsMs_;  // a ring of kRoundTripWindow, preallocated at construction
  std::size_t roundTripNext_ = 0;
  long roundTripCount_ = 0;
};

}  // namespace ballcloth::device
