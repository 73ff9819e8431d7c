// One row of a recorded session's samples.csv: one IMU sample of a run with the reference and the
// dead-reckoned contact point. The CSV columns, in this order, with their units in the names:
//
//   t_s, z1_cmd_mm, z2_cmd_mm, z1_mm, z2_mm, gyro_x_dps, gyro_y_dps, gyro_z_dps,
//   acc_x_g, acc_y_g, acc_z_g, roll_deg, pitch_deg, yaw_deg, Xcr_mm, Ycr_mm, Xce_mm, Yce_mm
//   [, Xc_model_mm, Yc_model_mm]    (only when the hand knows the model's Xc, e.g. simulated)
//   [, gyro_raw_x_dps, gyro_raw_y_dps, gyro_raw_z_dps, acc_raw_x_g, acc_raw_y_g, acc_raw_z_g]
//                                   (only when the hand corrected the IMU's readings: gyro_* and
//                                   acc_* are then corrected, these are as the IMU sent them)
//   [, Xcc_mm, Ycc_mm]              (only when the run had a feedback loop: the contact path the
//                                   loop commanded, the row's `commandMm`)
//
// The optional groups come whole and in this order. A row of a session with the command columns
// but without a command of its own is written nan,nan and reads back without one.
//
// Numbers are written in the shortest form that reads back to the same double, so a summary
// computed from a recording equals the one computed live.
//
// A live run's rows also carry the run's estimate of the ball's orientation (`orientation`, from
// RunEvaluator's BallEstimator), so the views show the run's own Q without a second estimator. It
// is not a CSV column: a replay's rows have none, and the replay derives Q from the recorded gyro
// with the same estimator and start rule, to the same bits.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <limits>
#include <optional>
#include <string_view>

#include "device/hand/sample.h"
#include "device/recording/contact_estimate.h"

namespace ballcloth::device {

struct SessionRow {
  Sample sample;                // tS is the run's time (0 at the start of the plan)
  Eigen::Vector2d XcrMm{0, 0};  // reference contact point
  Eigen::Vector2d XceMm{0, 0};  // dead-reckoned contact point from the gyro
  // The run's Q (body -> base) after this sample; set by RunEvaluator::add(), empty elsewhere.
  std::optional<Eigen::Quaterniond> orientation;
  // The contact path the run's feedback loop commanded at this row's time (the reference plus its
  // correction, FeedbackLoop::commandAt()); set by RunController when the run has a loop, and
  // read back from the Xcc_mm, Ycc_mm columns, so a replay's rows carry it too.
  std::optional<Eigen::Vector2d> commandMm;
  // The kinematic and the fused estimates of the contact point (device/run/ball_estimator.h,
  // docs/model.md section 5.7); set by RunEvaluator::add() and read back from the Xck_mm, Yck_mm,
  // Xcf_mm, Ycf_mm columns; empty in rows of a session recorded before them.
  std::optional<Eigen::Vector2d> XckMm;
  std::optional<Eigen::Vector2d> XcfMm;
};

// The row's estimate e of the contact point (XceMm for the gyro's); NaN when the row has none.
inline Eigen::Vector2d contactOf(const SessionRow& row, ContactEstimate e) {
  const auto orNaN = [](const std::optional<Eigen::Vector2d>& v) {
    return v.value_or(Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN()));
  };
  switch (e) {
    case ContactEstimate::kGyro:
      return row.XceMm;
    case ContactEstimate::kKinematic:
      return orNaN(row.XckMm);
    case ContactEstimate::kFused:
      break;
  }
  return orNaN(row.XcfMm);
}

inline constexpr std::array<std::string_view, 18> kSessionColumns = {
    "t_s",        "z1_cmd_mm",  "z2_cmd_mm", "z1_mm",   "z2_mm",   "gyro_x_dps",
    "gyro_y_dps", "gyro_z_dps", "acc_x_g",   "acc_y_g", "acc_z_g", "roll_deg",
    "pitch_deg",  "yaw_deg",    "Xcr_mm",    "Ycr_mm",  "Xce_mm",  "Yce_mm"};
inline constexpr std::array<std::string_view, 2> kSessionModelColumns = {"Xc_model_mm",
                                                                         "Yc_model_mm"};
inline constexpr std::array<std::string_view, 6> kSessionRawImuColumns = {
    "gyro_raw_x_dps", "gyro_raw_y_dps", "gyro_raw_z_dps",
    "acc_raw_x_g",    "acc_raw_y_g",    "acc_raw_z_g"};
inline constexpr std::array<std::string_view, 2> kSessionCommandColumns = {"Xcc_mm", "Ycc_mm"};

}  // namespace ballcloth::device
