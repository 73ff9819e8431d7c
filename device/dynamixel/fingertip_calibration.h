// Per-finger calibration of the two slider servos (docs/hardware.md, "Slider mapping"):
//
//   z = sign * (ticks - zeroTicks) * mmPerTick
//
// with the default pinion pitch radius 10 mm: mmPerTick = 2*pi*10/4096, zeroTicks = 2048. Saved
// to and loaded from a small JSON file; a damaged file is refused with a message that says what is
// wrong and where.
#pragma once

#include <array>
#include <cstdint>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>

namespace ballcloth::device::dxl {

struct FingerCalibration {
  std::uint8_t servoId = 1;
  std::int32_t zeroTicks = 2048;
  int sign = 1;  // +1 or -1
  double mmPerTick = 2.0 * std::numbers::pi * 10.0 / 4096.0;

  double toMm(std::int32_t ticks) const;
  // Rounded to the nearest tick; not clamped (the caller checks the 0..4095 range).
  std::int32_t toTicks(double zMm) const;
};

struct FingertipCalibration {
  std::array<FingerCalibration, 2> fingers{FingerCalibration{1}, FingerCalibration{2}};
};

// Message naming the bad value, or nothing when c is usable (distinct ids 0..252, sign +-1,
// mmPerTick finite and > 0, zeroTicks 0..4095).
std::optional<std::string> validate(const FingertipCalibration& c);

struct CalibrationLoad {
  std::optional<FingertipCalibration> calibration;
  std::string error;  // set when calibration is empty
};

// Pure JSON round trip (format: {"format": "ballcloth-fingertip-calibration", "version": 1,
// "fingers": [{"servo_id", "zero_ticks", "sign", "mm_per_tick"} x2]}).
std::string toJson(const FingertipCalibration& c);
CalibrationLoad parseCalibrationJson(std::string_view text);

// File I/O around the above. save returns an error message, empty on success; it writes a temporary
// file and renames it so that a crash never leaves a half-written calibration.
std::string saveCalibration(const std::string& path, const FingertipCalibration& c);
CalibrationLoad loadCalibration(const std::string& path);

}  // namespace ballcloth::device::dxl
