// DIR/sweep.csv of a spin-rate sweep (sweep_plan.h): one line per run, the header
//
//   target_deg_s,repeat,closed_loop,f_hz,radius_mm,radius_planned_mm,spin_deg_s,
//   spin_planned_deg_s,radius_true_mm,spin_true_deg_s,session
//
// closed_loop is 0 or 1; numbers are written so that they read back exactly; session is the
// session folder of the run (no commas: the sweep names the folders itself). radius_true_mm and
// spin_true_deg_s are the same figures by a simulated plant's truth (simulation only; empty for a
// run on the bench). A sweep.csv written before them (the header without the two) still reads.
//
// A sweep into a folder that already holds a sweep.csv merges into it: the new runs replace the
// old rows of the same target and loop (a re-run of that series), and every other row stays, so an
// open-loop sweep and a closed-loop sweep into one folder give one table with both series.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ballcloth::device {

struct SweepRow {
  double targetDegPerS = 0.0;
  int repeat = 1;
  bool closedLoop = false;
  double fHz = 0.0;
  double radiusMm = 0.0;         // mean radius of the dead-reckoned Xce about its centre
  double radiusPlannedMm = 0.0;  // the plan's C
  double spinDegPerS = 0.0;      // net rotation over the whole cycles / their time, signed
  double spinPlannedDegPerS = 0.0;
  // By the simulated plant's truth: the radius of the true contact point's circle and the true
  // ball's spin; none on a real bench.
  std::optional<double> radiusTrueMm;
  std::optional<double> spinTrueDegPerS;
  std::string session;
};

inline constexpr std::string_view kSweepCsvHeader =
    "target_deg_s,repeat,closed_loop,f_hz,radius_mm,radius_planned_mm,spin_deg_s,"
    "spin_planned_deg_s,radius_true_mm,spin_true_deg_s,session";
// The header of the tables written before the truth columns.
inline constexpr std::string_view kSweepCsvHeaderWithoutTruth =
    "target_deg_s,repeat,closed_loop,f_hz,radius_mm,radius_planned_mm,spin_deg_s,"
    "spin_planned_deg_s,session";

std::string formatSweepCsv(const std::vector<SweepRow>& rows);

struct SweepCsv {
  bool ok = false;
  std::string error;  // names the 1-based line and the column
  std::vector<SweepRow> rows;
};
SweepCsv parseSweepCsv(std::string_view text);

// `existing` with the series (target, loop) that `added` holds replaced by added's rows, ordered by
// loop, target and repeat.
std::vector<SweepRow> mergeSweepRows(std::vector<SweepRow> existing,
                                     const std::vector<SweepRow>& added);

// Reads DIR/sweep.csv; an absent file is an empty table. Fails naming the file and the line.
SweepCsv readSweepCsv(const std::filesystem::path& file);
// Writes beside and renames over. Returns an error message, empty on success.
std::string writeSweepCsv(const std::filesystem::path& file, const std::vector<SweepRow>& rows);

}  // namespace ballcloth::device
