// The model identified from a recorded session (model/identification.h, docs/model.md section 11)
// as the planner uses it, and its file: a versioned JSON object,
//
//   {"format": "ballcloth-identified-model", "version": 1,
//    "k", "B" [[B00, B01], [B10, B11]], "k_model", "gain_ratio", "spin_efficiency", "lag_s",
//    "gyro_bias_dps" [x, y, z] | null, "residual_mm", "samples", "duration_s", "session",
//    "std_error": {"k", "B_column_deg" [c1, c2], "spin_efficiency", "lag_s", "gyro_bias_dps"},
//    "slip_indicator" | null}
//
// k is the effective gain from the fingertip heights to the dead-reckoned contact point: the IMU
// cannot tell the ball's roll efficiency from a wrong geometry, so it is their product; k_model is
// the gain of the planner's geometry and gain_ratio = k / k_model. slip_indicator is the gyro's
// contact path over the kinematic one over the session (docs/model.md section 5.7), an independent
// reading of much the same product; files without it read as null. `identify --json` prints the
// same object.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "model/linear_map.h"

namespace ballcloth::device {

inline constexpr std::string_view kIdentifiedModelFormat = "ballcloth-identified-model";
inline constexpr int kIdentifiedModelVersion = 1;

struct IdentifiedModel {
  model::LinearMap map;  // effective k and B
  double kStdError = 0.0;
  Eigen::Vector2d columnDeg{0, 0};  // angles of B's columns from the x axis
  Eigen::Vector2d columnStdErrorDeg{0, 0};
  double kModel = 0.0;  // the planner's geometry's fitted k
  double spinEfficiency = 1.0;
  double spinEfficiencyStdError = 0.0;
  double lagS = 0.0;
  double lagStdErrorS = 0.0;
  std::optional<Eigen::Vector3d> gyroBiasDps;  // empty: no rest segment to take it from
  Eigen::Vector3d gyroBiasStdErrorDps{0, 0, 0};
  double residualMm = 0.0;
  int samples = 0;
  double durationS = 0.0;
  std::string session;  // the session folder it came from
  // The gyro's contact path over the kinematic one over the session; empty: no kinematic path.
  std::optional<double> slipIndicator;

  double gainRatio() const { return kModel > 0.0 ? map.k / kModel : 0.0; }
};

// A message naming the bad field, or nothing: k > 0, B's columns unit and not parallel, the spin
// efficiency in (0, 2], the lag in [0, 1] s, everything finite.
std::optional<std::string> validate(const IdentifiedModel& m);

nlohmann::json toJson(const IdentifiedModel& m);
// Throws std::invalid_argument naming the field (missing, wrong type, out of range, another format
// or a newer version).
IdentifiedModel identifiedModelFromJson(const nlohmann::json& j);

// Writes beside and renames over; returns an error message naming the file, empty on success.
std::string saveIdentifiedModel(const IdentifiedModel& m, const std::string& path);
// Throws std::runtime_error naming the file and the field.
IdentifiedModel loadIdentifiedModel(const std::string& path);

}  // namespace ballcloth::device
