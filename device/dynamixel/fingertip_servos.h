// FingertipServos: the driver for the two slider servos that raise and lower fingertips 1 and 2
// (docs/hardware.md). Both goals go out in one SYNC WRITE and both present positions come back in
// one SYNC READ, so the two fingers are commanded and sampled together; heights are in mm through
// the per-finger calibration. The driver does not enforce travel limits in software (the hand's
// safety layer does); writePositionLimits() programs the same limits into the servos as a second
// line.
#pragma once

#include <Eigen/Core>
#include <array>

#include "device/dynamixel/bus_client.h"
#include "device/dynamixel/fingertip_calibration.h"

namespace ballcloth::device::dxl {

class FingertipServos {
 public:
  // bus must outlive the driver.
  FingertipServos(BusClient& bus, FingertipCalibration calibration);

  const FingertipCalibration& calibration() const { return calibration_; }
  void setCalibration(const FingertipCalibration& c) { calibration_ = c; }

  // Pings both servos; fails when one does not answer.
  BusResult<std::array<PingReply, 2>> ping();
  // Torque Enable of both servos in one SYNC WRITE.
  BusStatus setTorque(bool on);
  // Reads Torque Enable of both; true only when both are on.
  BusResult<bool> torqueEnabled();
  // Goal Position of both in one SYNC WRITE. Fails with kInvalidArgument, sending nothing, when a
  // height maps outside 0..4095 ticks.
  BusStatus setGoalsMm(const Eigen::Vector2d& zMm);
  BusStatus setGoalTicks(const std::array<std::int32_t, 2>& ticks);
  // Present Position of both in one SYNC READ.
  BusResult<Eigen::Vector2d> presentMm();
  BusResult<std::array<std::int32_t, 2>> presentTicks();
  // Hardware Error Status of both (0 = healthy); describeHardwareError() turns it into words.
  BusResult<std::array<std::uint8_t, 2>> hardwareErrors();
  // Turns torque off (EEPROM is writable only then) and writes Min/Max Position Limit of each
  // servo to the ticks of [zMinMm, zMaxMm] under its calibration. Torque stays off afterwards.
  BusStatus writePositionLimits(double zMinMm, double zMaxMm);
  // Reboots both (clears a hardware alert; torque is off afterwards).
  BusStatus reboot();

 private:
  std::array<std::uint8_t, 2> ids() const;

  BusClient& bus_;
  FingertipCalibration calibration_;
};

}  // namespace ballcloth::device::dxl
