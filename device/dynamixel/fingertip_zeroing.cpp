#include "device/dynamixel/fingertip_zeroing.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <thread>

#include "device/dynamixel/control_table.h"

namespace ballcloth::device::dxl {
namespace {

std::string mm(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

}  // namespace

double mmPerTickForPinionRadius(double radiusMm) {
  return 2.0 * std::numbers::pi * radiusMm / double(kTicksPerTurn);
}

double pinionRadiusForMmPerTick(double mmPerTick) {
  return mmPerTick * double(kTicksPerTurn) / (2.0 * std::numbers::pi);
}

FingertipZeroing::FingertipZeroing(FingertipServos& servos, ZeroingOptions options)
    : servos_(servos), options_(options) {}

BusResult<std::array<std::int32_t, 2>> FingertipZeroing::presentTicks() {
  return servos_.presentTicks();
}

std::string FingertipZeroing::holdWithTorque(std::array<std::int32_t, 2>& present) {
  const auto now = servos_.presentTicks();
  if (!now.ok()) return "cannot read the fingertips' positions: " + now.status.message;
  present = now.value;
  const auto torque = servos_.torqueEnabled();
  if (!torque.ok()) return "cannot read the servos' torque: " + torque.status.message;
  if (torque.value && goals_) return {};
  // Hold where they stand before torque comes on, so that nothing jumps to an old goal.
  if (const BusStatus s = servos_.setGoalTicks(present); !s.ok()) {
    return "cannot hold the fingertips where they are: " + s.message;
  }
  goals_ = present;
  if (!torque.value) {
    if (const BusStatus s = servos_.setTorque(true); !s.ok()) {
      return "cannot turn the servos' torque on: " + s.message;
    }
  }
  return {};
}

FingerMove FingertipZeroing::moveTo(int finger, std::int32_t fromTicks, std::int32_t goalTicks) {
  FingerMove m;
  m.fromTicks = fromTicks;
  m.goalTicks = goalTicks;
  m.presentTicks = fromTicks;
  if (goalTicks < 0 || goalTicks > kMaxPositionTicks) {
    m.error = "finger " + std::to_string(finger + 1) + " would go to " + std::to_string(goalTicks) +
              " ticks, outside the servo's 0..4095";
    return m;
  }
  std::array<std::int32_t, 2> goals = *goals_;
  goals[static_cast<std::size_t>(finger)] = goalTicks;
  if (const BusStatus s = servos_.setGoalTicks(goals); !s.ok()) {
    m.error = "cannot move finger " + std::to_string(finger + 1) + ": " + s.message;
    return m;
  }
  goals_ = goals;
  const auto deadline = std::chrono::steady_clock::now() + options_.settleTimeout;
  std::optional<std::int32_t> last;
  while (true) {
    const auto p = servos_.presentTicks();
    if (!p.ok()) {
      m.error =
          "cannot read finger " + std::to_string(finger + 1) + "'s position: " + p.status.message;
      return m;
    }
    m.presentTicks = p.value[static_cast<std::size_t>(finger)];
    // Arrived: near the goal and no longer moving (two readings alike), so the ticks reported are
    // where the fingertip stays.
    if (std::abs(m.presentTicks - goalTicks) <= options_.arrivedWithinTicks &&
        last == m.presentTicks) {
      return m;
    }
    last = m.presentTicks;
    if (std::chrono::steady_clock::now() >= deadline) {
      m.error = "finger " + std::to_string(finger + 1) + " did not reach " +
                std::to_string(goalTicks) + " ticks within " +
                std::to_string(options_.settleTimeout.count()) + " ms (it stands at " +
                std::to_string(m.presentTicks) + "): is it blocked, or its torque off?";
      return m;
    }
    std::this_thread::sleep_for(options_.poll);
  }
}

FingerMove FingertipZeroing::jog(int finger, double deltaMm) {
  FingerMove m;
  if (finger != 0 && finger != 1) {
    m.error = "FINGER must be 1 or 2";
    return m;
  }
  if (!std::isfinite(deltaMm) || std::abs(deltaMm) > options_.maxJogMm) {
    m.error = "a jog must be at most " + mm(options_.maxJogMm) + " mm, got " + mm(deltaMm);
    return m;
  }
  std::array<std::int32_t, 2> present{};
  if (std::string e = holdWithTorque(present); !e.empty()) {
    m.error = e;
    return m;
  }
  const FingerCalibration& f = servos_.calibration().fingers[static_cast<std::size_t>(finger)];
  const std::int32_t from = present[static_cast<std::size_t>(finger)];
  const std::int32_t delta =
      static_cast<std::int32_t>(std::lround(deltaMm / (f.sign * f.mmPerTick)));
  return moveTo(finger, from, from + delta);
}

FingerMove FingertipZeroing::checkDirection(int finger, double upMm) {
  FingerMove up = jog(finger, upMm);
  if (!up.ok()) return up;
  const FingerMove back = moveTo(finger, up.presentTicks, up.fromTicks);
  if (!back.ok()) up.error = back.error;
  return up;
}

FingertipCalibration withZero(FingertipCalibration c, const std::array<std::int32_t, 2>& present) {
  for (std::size_t i = 0; i < 2; ++i) c.fingers[i].zeroTicks = present[i];
  return c;
}

FingertipCalibration withConfirmedDirection(FingertipCalibration c, int finger, bool rose) {
  if (!rose) c.fingers[static_cast<std::size_t>(finger)].sign *= -1;
  return c;
}

}  // namespace ballcloth::device::dxl
