// The bench profile: everything one bench needs in one versioned JSON file (docs/hardware.md section 10,
// "Bench profile"): the two ports with their USB identity (found again by serial number after a
// replug under another name, port_list.h) and bauds, the fingertip calibration (servo ids, zero
// ticks, signs, mm per tick), the IMU's output rate, gyro bias and mounting tilt (imu_correction.h),
// the geometry a, A, R, and a slot for an identified bench model (a JSON object kept as it is).
//
//   {"format": "ballcloth-bench-profile", "version": 1,
//    "servo": {"port", "usb_serial", "baud"},
//    "imu": {"port", "usb_serial", "baud", "rate_hz", "gyro_bias_dps": [x, y, z],
//            "gyro_std_dps": [x, y, z], "mount_roll_deg", "mount_pitch_deg"},
//    "calibration": {fingertip calibration, fingertip_calibration.h},
//    "geometry": {"a", "A", "R"}, "bench_model": {...} or null}
//
// Every section but the format and the version is optional. A fingertip calibration file (its own
// format, the older way to keep a bench) reads as a profile with only the calibration, with a note
// that says so. A damaged file, a newer version or a wrong field is refused with a message that
// names the field; nothing is half-read.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "device/dynamixel/fingertip_calibration.h"
#include "device/hand/hand_factory.h"
#include "device/hand/imu_correction.h"
#include "device/transport/port_list.h"
#include "model/params.h"

namespace ballcloth::device {

inline constexpr std::string_view kBenchProfileFormat = "ballcloth-bench-profile";
inline constexpr int kBenchProfileVersion = 1;

struct ProfilePort {
  std::string path;
  std::string usbSerial;  // empty: found by path only
  int baud = 0;           // 0: the program's default (the IMU's: detect)
};

struct ProfileImu {
  ProfilePort port;
  int rateHz = 0;  // 0: not recorded
  ImuCorrection correction;
  std::optional<Eigen::Vector3d> gyroStdDps;  // the spread of the bias measurement
};

struct BenchProfile {
  std::optional<ProfilePort> servo;
  std::optional<ProfileImu> imu;
  std::optional<dxl::FingertipCalibration> calibration;
  std::optional<model::Params> geometry;  // a, A, R; the rest at their defaults
  nlohmann::json benchModel;              // null or an object, kept as read
};

// Why a profile was refused, as data, for a front end to word (the GUI in its language); the
// English of describe() is what ProfileLoad::error says.
enum class ProfileProblemCode {
  kNone,
  kUnreadable,       // the file is missing or not readable
  kNotJson,          // not valid JSON (damaged or truncated)
  kNotObject,        // the top level is not a JSON object
  kNotProfile,       // "format" names neither a bench profile nor a fingertip calibration
  kBadVersion,       // "version" is not a whole number from 1
  kNewerVersion,     // "version" (value) is newer than kBenchProfileVersion
  kUnknownField,     // field is not one a profile has
  kNotAnObject,      // field must be a JSON object
  kNotObjectOrNull,  // field must be a JSON object or null
  kNotText,          // field must be text
  kNotNumber,        // field must be a (finite) number
  kNotWholeNumber,   // field must be a whole number lo..hi
  kNotThreeNumbers,  // field must be 3 numbers [x, y, z]
  kOutOfRange,       // field must lie within lo..hi (each axis of a vector)
  kBadGeometry,      // the geometry (geometry, with the file's a, A, R) is not a usable one
  kBadCalibration,   // the calibration section: calibration says what
  kUnexpected,       // content the checks above did not foresee; detail: the JSON library's words
};

struct ProfileProblem {
  ProfileProblemCode code = ProfileProblemCode::kNone;
  std::string path;   // the file, when the profile was loaded from one
  std::string field;  // the JSON path, e.g. "imu.baud", "geometry", "servo.speed"
  std::string value;  // the offending value as JSON text (shortened), empty when there is none
  double lo = 0.0;    // kNotWholeNumber, kOutOfRange: the range
  double hi = 0.0;
  model::Params geometry;               // kBadGeometry: the params the file's a, A, R make
  dxl::CalibrationProblem calibration;  // kBadCalibration
  std::string detail;                   // kUnexpected, kBadGeometry: the English reason
};

// The English text of a problem without the file, e.g. "imu.baud: expected a whole number
// 0..4000000, got \"fast\"".
std::string describe(const ProfileProblem& p);

struct ProfileLoad {
  std::optional<BenchProfile> profile;
  std::string error;       // set when profile is empty (English, naming the file when loaded)
  ProfileProblem problem;  // the same as data
  std::string note;        // set when the file was read in an older form (what was migrated)
  bool fromCalibrationFile = false;  // that older form: a fingertip calibration file
};

nlohmann::json toJson(const BenchProfile& p);
std::string toJsonText(const BenchProfile& p);
ProfileLoad parseBenchProfile(std::string_view text);

// Writes beside and renames over; returns the error, empty on success.
std::string saveBenchProfile(const std::string& path, const BenchProfile& p);
// Errors and notes name the file.
ProfileLoad loadBenchProfile(const std::string& path);

// The path to open for a profile port today: the listed port with its USB serial number when there
// is one, else the saved path.
std::string resolvePortPath(const ProfilePort& port, const std::vector<PortInfo>& ports);

// Fills the serial hand's options from the profile: the ports that are still empty (found by USB
// serial among ports), the bauds that are still at their defaults, the calibration, the IMU
// correction and, when withGeometry, a, A, R of options.params. Sets kind to kSerial.
void applyBenchProfile(const BenchProfile& p, const std::vector<PortInfo>& ports,
                       bool withGeometry, HandOptions& options);

}  // namespace ballcloth::device
