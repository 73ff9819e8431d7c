// EmulatedServoBus: the Dynamixel bus that ballcloth-sim runs (DynamixelBusSim with its XM430
// servos, device/emulators) on an in-memory line instead of a pseudo-terminal. attach() makes it
// the device behind a FakeTransport: every write the driver makes is fed to the servos, and each
// status packet they send back is queued as one input chunk, as each servo on a real bus sends its
// own packet after its return delay (the delay itself is not waited for). That lets a
// FaultInjectingTransport in front of the fake hit one servo's packet of a SYNC READ.
//
// Time: the servos move (torque on: Present Position follows the goal along its profile) by the
// clock given, read before every instruction; without one the clock stands still and only
// advance() moves them, which keeps unit tests exact. Every change of a Goal Position is logged
// with its time, so a test can see what reached the servos, not what the driver meant to send.
// Thread-safe: a hand's servo thread, its IMU thread (presentTicks()) and the test may call in.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <mutex>
#include <span>
#include <vector>

#include "device/emulators/dynamixel_bus_sim.h"
#include "tests/support/fake_transport.h"

namespace ballcloth::device {

class EmulatedServoBus {
 public:
  using ClockS = std::function<double()>;

  // One Goal Position change as it reached the servos: when (by the bus's clock) and both goals of
  // the servos with ids 1 and 2, in ticks.
  struct GoalChange {
    double tS = 0.0;
    std::array<std::int32_t, 2> ticks{};
  };

  // The servos listen at servoBaud; the driver's port must be set to it for them to hear.
  explicit EmulatedServoBus(std::vector<std::uint8_t> ids = {1, 2}, ClockS nowS = {},
                            int servoBaud = 57600);

  // Plays the bus behind transport (replaces its responder); this bus must outlive the transport's
  // use. Several transports may be attached over time (a hand that reopens its port).
  void attach(FakeTransport& transport);

  // Runs f(DynamixelBusSim&) with the bus locked, for setup and inspection (a servo's registers,
  // an injected hardware error, a servo taken off the bus).
  template <class F>
  auto with(F&& f) {
    std::lock_guard lock(mutex_);
    return f(sim_);
  }
  // Advances the servos' motion by dtS seconds.
  void advance(double dtS);
  // Moves servo id to ticks at once, leaving its torque as it was (a test's starting pose).
  void placeServo(std::uint8_t id, std::int32_t ticks);

  // Present Position of the servos with ids 1 and 2 (what the emulated IMU's ball rests on).
  std::array<std::int32_t, 2> presentTicks();
  std::vector<GoalChange> goalLog() const;

 private:
  void onWrite(FakeTransport& transport, std::span<const std::uint8_t> bytes);
  void advanceToNowLocked();
  std::array<std::int32_t, 2> goalsLocked() const;

  mutable std::mutex mutex_;
  DynamixelBusSim sim_;
  ClockS nowS_;
  double lastS_ = 0.0;
  std::vector<GoalChange> goalLog_;
};

}  // namespace ballcloth::device
