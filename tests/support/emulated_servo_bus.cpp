#include "tests/support/emulated_servo_bus.h"

#include <algorithm>

#include "device/dynamixel/control_table.h"

namespace ballcloth::device {
namespace {

// Far longer than any move across one turn at the slowest profile the tests set.
constexpr double kPlacementS = 60.0;

std::uint8_t byte(std::int64_t v, int i) { return static_cast<std::uint8_t>(v >> (8 * i)); }

}  // namespace

EmulatedServoBus::EmulatedServoBus(std::vector<std::uint8_t> ids, ClockS nowS, int servoBaud)
    : sim_(ids, 2048, servoBaud), nowS_(std::move(nowS)), lastS_(nowS_ ? nowS_() : 0.0) {}

void EmulatedServoBus::attach(FakeTransport& transport) {
  transport.setResponder(
      [this](FakeTransport& t, std::span<const std::uint8_t> bytes) { onWrite(t, bytes); });
}

void EmulatedServoBus::advanceToNowLocked() {
  if (!nowS_) return;
  const double now = nowS_();
  if (now > lastS_) sim_.advance(now - lastS_);
  lastS_ = now;
}

std::array<std::int32_t, 2> EmulatedServoBus::goalsLocked() const {
  std::array<std::int32_t, 2> ticks{};
  for (std::uint8_t id : {1, 2}) {
    if (const DynamixelServoSim* s = sim_.servo(id)) ticks[id - 1] = s->goalPositionTicks();
  }
  return ticks;
}

void EmulatedServoBus::onWrite(FakeTransport& transport, std::span<const std::uint8_t> bytes) {
  std::vector<dxl::Bytes> packets;
  {
    std::lock_guard lock(mutex_);
    advanceToNowLocked();
    const auto before = goalsLocked();
    // The servos hear the driver only at their own baud (a transport not yet set has none).
    if (transport.baud() > 0) sim_.setHostBaud(transport.baud());
    for (BusReply& r : sim_.feedTimed(bytes)) packets.push_back(std::move(r.bytes));
    if (const auto after = goalsLocked(); after != before) {
      goalLog_.push_back({nowS_ ? lastS_ : 0.0, after});
    }
  }
  for (const dxl::Bytes& p : packets) transport.pushInput(p);
}

void EmulatedServoBus::advance(double dtS) {
  std::lock_guard lock(mutex_);
  sim_.advance(dtS);
}

void EmulatedServoBus::placeServo(std::uint8_t id, std::int32_t ticks) {
  std::lock_guard lock(mutex_);
  DynamixelServoSim* s = sim_.servo(id);
  if (s == nullptr) return;
  const bool wasOn = s->torqueOn();
  const std::uint8_t on[] = {1};
  const std::uint8_t off[] = {0};
  const std::uint8_t goal[] = {byte(ticks, 0), byte(ticks, 1), byte(ticks, 2), byte(ticks, 3)};
  s->write(dxl::reg::kTorqueEnable.address, on);
  s->write(dxl::reg::kGoalPosition.address, goal);
  s->advance(kPlacementS);
  if (!wasOn) s->write(dxl::reg::kTorqueEnable.address, off);
}

std::array<std::int32_t, 2> EmulatedServoBus::presentTicks() {
  std::lock_guard lock(mutex_);
  advanceToNowLocked();
  std::array<std::int32_t, 2> ticks{};
  for (std::uint8_t id : {1, 2}) {
    if (const DynamixelServoSim* s = sim_.servo(id)) ticks[id - 1] = s->presentPositionTicks();
  }
  return ticks;
}

std::vector<EmulatedServoBus::GoalChange> EmulatedServoBus::goalLog() const {
  std::lock_guard lock(mutex_);
  return goalLog_;
}

}  // namespace ballcloth::device
