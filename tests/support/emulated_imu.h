// EmulatedImu: the WitMotion IMU that ballcloth-sim runs (WitmotionImuSim, device/emulators) as an
// in-memory Transport, the sensor's end of its serial link. Reads return the frame sets the sensor
// has sent by now, one set per chunk; writes reach the sensor's command receiver (output rate).
//
// Paced by the Clock given (the steady clock by default), which must be the one the drivers
// that read it (the serial hand's IMU thread, the baud detector) time their waits and watchdogs
// on: a read waits until the next set is due or its timeout ends. With a ManualClock the
// sensor sends exactly the sets that fall due in the test's time. A stall longer than a second is
// skipped, as the sensor does. At any baud but the sensor's, every set is replaced by as many bytes
// of noise (a UART sampling at the wrong rate sees garbage, never frames), and commands are lost.
// The sensor's baud is its own (WitmotionImuSim::baud()): a baud command and a save move it.
//
// The ball rests on the fingertips that presentTicks() reports (EmulatedServoBus::presentTicks()
// for a whole bench). Thread-safe in the way Transport asks for.
#pragma once

#include <array>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <random>
#include <vector>

#include "device/common/clock.h"
#include "device/emulators/witmotion_imu_sim.h"
#include "device/transport/transport.h"

namespace ballcloth::device {

class EmulatedImu final : public Transport {
 public:
  using PresentTicks = std::function<std::array<std::int32_t, 2>()>;

  // The sensor talks at deviceBaud until a baud command and a save change it; presentTicks empty =
  // both fingertips at their zero.
  EmulatedImu(std::string path, WitmotionImuSim sensor, int deviceBaud,
              PresentTicks presentTicks = {}, std::shared_ptr<Clock> clock = steadyClock());

  std::string path() const override { return path_; }
  TransportStatus open(int baud) override;
  TransportStatus setBaud(int baud) override;
  int baud() const override;
  void close() override;
  bool isOpen() const override;
  IoResult write(std::span<const std::uint8_t> bytes) override;
  IoResult read(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) override;
  void flushInput() override;
  TransportStatus lastError() const override;

  std::uint64_t frameSetsSent() const;
  double rateHz() const;
  int deviceBaud() const;
  ImuSimStats sensorStats() const;

 private:
  // Lets the sensor catch up with the clock; queues what it sent. mutex_ held.
  void catchUpLocked();

  const std::string path_;
  PresentTicks presentTicks_;
  const std::shared_ptr<Clock> clock_;
  mutable std::mutex mutex_;
  std::condition_variable closed_;
  WitmotionImuSim sensor_;
  std::mt19937 noise_{12345};
  bool open_ = false;
  int baud_ = 0;
  double lastS_ = 0.0;
  std::vector<std::uint8_t> sent_;  // one frame set, reused
  std::vector<std::vector<std::uint8_t>> pending_;
  std::size_t frontOffset_ = 0;
};

}  // namespace ballcloth::device
