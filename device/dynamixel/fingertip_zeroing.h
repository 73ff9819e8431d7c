// Bench bring-up of the two fingertip sliders (docs/hardware.md section 5, "Slider mapping", and
// 5.1, "Zero and direction"): jog a fingertip by a distance from where it stands, record the present ticks of
// both as the calibration's zero once the cloth is level, and check each servo's direction by
// moving its fingertip up 2 mm and having the operator say whether it rose (the sign in the
// calibration). The mm per tick comes from the pinion's pitch radius.
//
// Every move leaves torque on and the other fingertip holding where it stands. Moves wait for the
// servo to arrive (present within a few ticks of the goal and still) for at most settleTimeout,
// polling the bus; they never leave 0..4095 ticks.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "device/dynamixel/fingertip_calibration.h"
#include "device/dynamixel/fingertip_servos.h"

namespace ballcloth::device::dxl {

// 2 pi r / 4096: the slider travel per tick of a pinion of pitch radius r (mm, > 0).
double mmPerTickForPinionRadius(double radiusMm);
// The inverse, for showing a calibration.
double pinionRadiusForMmPerTick(double mmPerTick);

struct ZeroingOptions {
  std::chrono::milliseconds settleTimeout{2000};
  std::chrono::milliseconds poll{20};
  std::int32_t arrivedWithinTicks = 2;
  double maxJogMm = 10.0;
};

struct FingerMove {
  std::string error;  // empty on success
  std::int32_t fromTicks = 0;
  std::int32_t goalTicks = 0;
  std::int32_t presentTicks = 0;  // after the move
  bool ok() const { return error.empty(); }
  std::int32_t movedTicks() const { return presentTicks - fromTicks; }
};

class FingertipZeroing {
 public:
  // servos must outlive this; its calibration gives the ids, the signs and the mm per tick.
  explicit FingertipZeroing(FingertipServos& servos, ZeroingOptions options = {});

  // Moves finger (0 or 1) by deltaMm along the calibration's "up" from where it stands, turning
  // torque on (both fingertips holding their present position first) when it is off.
  FingerMove jog(int finger, double deltaMm);
  // The present ticks of both: the zero to record once the cloth is level.
  BusResult<std::array<std::int32_t, 2>> presentTicks();
  // Moves finger up by upMm (2 mm), waits, and moves it back; movedTicks() is the way up.
  FingerMove checkDirection(int finger, double upMm = 2.0);

 private:
  FingerMove moveTo(int finger, std::int32_t fromTicks, std::int32_t goalTicks);
  std::string holdWithTorque(std::array<std::int32_t, 2>& present);

  FingertipServos& servos_;
  ZeroingOptions options_;
  std::optional<std::array<std::int32_t, 2>> goals_;  // what this session last commanded
};

// The calibration with zero ticks set to present.
FingertipCalibration withZero(FingertipCalibration c, const std::array<std::int32_t, 2>& present);
// The calibration with finger's sign confirmed by the operator: rose is whether the fingertip went
// up when asked to move up (the sign stays), or down (the sign flips).
FingertipCalibration withConfirmedDirection(FingertipCalibration c, int finger, bool rose);

}  // namespace ballcloth::device::dxl
