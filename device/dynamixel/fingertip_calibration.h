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

  friend bool operator==(const FingerCalibration&, const FingerCalibration&) = default;
};

struct FingertipCalibration {
  std::array<FingerCalibration, 2> fingers{FingerCalibration{1}, FingerCalibration{2}};

  friend bool operator==(const FingertipCalibration&, const FingertipCalibration&) = default;
};

// What is wrong with a calibration or its file, as data: the CLI prints the English message that
// goes with it, the GUI words the code and its fields with tr() (widgets/common/device_text.h).
enum class CalibrationProblemCode {
  kNone,
  kUnreadable,       // the file is missing or not readable
  kNotJson,          // not valid JSON (damaged or truncated)
  kNotObject,        // the top level is not a JSON object
  kNotCalibration,   // "format" is not the fingertip calibration's
  kVersion,          // an unsupported "version"
  kFingerCount,      // "fingers" is not an array of exactly 2 entries
  kFingerNotObject,  // finger is not an object
  kMissing,          // finger's field is missing
  kNotInteger,       // finger's field must be an integer
  kNotNumber,        // finger's field must be a number
  kOutOfRange,       // finger's field (value) is outside its range
  kSameServoId,      // both fingers use servo id value
  kWriteFailed,      // writing the file failed; detail says why
};

struct CalibrationProblem {
  CalibrationProblemCode code = CalibrationProblemCode::kNone;
  int finger = 0;     // 1 or 2; 0 when the problem is not one finger's
  std::string field;  // the JSON name: "servo_id", "zero_ticks", "sign" or "mm_per_tick"
  double value = 0.0;
  std::string detail;  // kWriteFailed: the operating system's reason
};

// The English text of a problem, e.g. "fingers[1].sign must be 1 or -1, got 0".
std::string describe(const CalibrationProblem& p);

// What is wrong, or nothing when c is usable (distinct ids 0..252, sign +-1, mmPerTick finite and
// > 0, zeroTicks 0..4095).
std::optional<CalibrationProblem> checkCalibration(const FingertipCalibration& c);
// The same as describe(*checkCalibration(c)).
std::optional<std::string> validate(const FingertipCalibration& c);

struct CalibrationLoad {
  std::optional<FingertipCalibration> calibration;
  std::string error;            // set when calibration is empty (English)
  CalibrationProblem problem;   // the same as data
};

// Pure JSON round trip (format: {"format": "ballcloth-fingertip-calibration", "version": 1,
// "fingers": [{"servo_id", "zero_ticks", "sign", "mm_per_tick"} x2]}).
std::string toJson(const FingertipCalibration& c);
CalibrationLoad parseCalibrationJson(std::string_view text);

// File I/O around the above. save returns an error message, empty on success; it writes a temporary
// file and renames it so that a crash never leaves a half-written calibration.
std::string saveCalibration(const std::string& path, const FingertipCalibration& c);
// The same, with the problem as data (code kNone on success).
CalibrationProblem writeCalibration(const std::string& path, const FingertipCalibration& c);
CalibrationLoad loadCalibration(const std::string& path);

}  // namespace ballcloth::device::dxl
