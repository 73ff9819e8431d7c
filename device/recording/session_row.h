// One row of a recorded session's samples.csv: what the bench knew of one IMU sample of a run
// (BenchRow: the sample, the reference, the run's estimates) and, on a simulated plant, the plant's
// truth at that instant. The CSV columns, in this order, with their units in the names:
//
//   t_s, z1_cmd_mm, z2_cmd_mm, z1_mm, z2_mm, gyro_x_dps, gyro_y_dps, gyro_z_dps,
//   acc_x_g, acc_y_g, acc_z_g, roll_deg, pitch_deg, yaw_deg, Xcr_mm, Ycr_mm, Xce_mm, Yce_mm
//   [, Xc_model_mm, Yc_model_mm]    (read only: sessions of simulated hands before the truth
//                                   columns; read as a truth without pose)
//   [, Xc_true_mm, Yc_true_mm, xG_true_mm, yG_true_mm, zG_true_mm,
//      q_true_w, q_true_x, q_true_y, q_true_z]
//                                   (only from a simulated plant: its truth, plant_truth.h; the
//                                   contact point in the flat-cloth frame, the ball's centre in
//                                   the base frame, its orientation body -> base)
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
#include <optional>
#include <string_view>
#include <utility>

#include "device/hand/plant_truth.h"
#include "device/recording/bench_row.h"

namespace ballcloth::device {

// A BenchRow is what the controllers see; the truth goes only to the recorder and the views.
struct SessionRow : BenchRow {
  SessionRow() = default;
  explicit SessionRow(BenchRow bench, std::optional<PlantTruth> t = std::nullopt)
      : BenchRow(std::move(bench)), truth(std::move(t)) {}
  std::optional<PlantTruth> truth;
};

inline constexpr std::array<std::string_view, 18> kSessionColumns = {
    "t_s",        "z1_cmd_mm",  "z2_cmd_mm", "z1_mm",   "z2_mm",   "gyro_x_dps",
    "gyro_y_dps", "gyro_z_dps", "acc_x_g",   "acc_y_g", "acc_z_g", "roll_deg",
    "pitch_deg",  "yaw_deg",    "Xcr_mm",    "Ycr_mm",  "Xce_mm",  "Yce_mm"};
inline constexpr std::array<std::string_view, 2> kSessionModelColumns = {"Xc_model_mm",
                                                                         "Yc_model_mm"};
inline constexpr std::array<std::string_view, 9> kSessionTruthColumns = {
    "Xc_true_mm", "Yc_true_mm", "xG_true_mm", "yG_true_mm", "zG_true_mm",
    "q_true_w",   "q_true_x",   "q_true_y",   "q_true_z"};
inline constexpr std::array<std::string_view, 6> kSessionRawImuColumns = {
    "gyro_raw_x_dps", "gyro_raw_y_dps", "gyro_raw_z_dps",
    "acc_raw_x_g",    "acc_raw_y_g",    "acc_raw_z_g"};
inline constexpr std::array<std::string_view, 2> kSessionCommandColumns = {"Xcc_mm", "Ycc_mm"};

}  // namespace ballcloth::device
