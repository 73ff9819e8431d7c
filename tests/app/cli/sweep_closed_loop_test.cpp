// ballcloth-cli sweep --closed-loop both on a simulated bench whose ball turns only 70 % of what
// the cloth's contact path gives it (--spin-efficiency 0.7, docs/model.md section 10): the open-loop
// runs reach about 70 % of the target, and the closed loop (docs/model.md section 12.2), which
// measures the efficiency in the first cycle and widens the circle for the rest, brings the run's
// mean spin to within 10 % of the target given enough cycles. Both series land in sweep.csv and in
// the figures' legend.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/cli/child_process_pool.h"
#include "device/run/sweep_table.h"

namespace ballcloth::cli {
namespace {

namespace fs = std::filesystem;

// The efficiency the bench is given, and what each loop must reach of the target.
constexpr double kSpinEfficiency = 0.7;
constexpr double kClosedLoopTolerance = 0.10;  // |spin / target - 1|
constexpr double kOpenLoopTolerance = 0.10;    // |spin / target - 0.7|

std::string fileText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The text an SVG of PLplot's svg driver shows: the content of its elements with the tags left
// out and the character references (&#xHH;, which it writes for every character) decoded; ASCII
// only, which is all the English legend needs.
std::string svgText(const std::string& svg) {
  std::string text;
  bool inTag = false;
  for (std::size_t i = 0; i < svg.size(); ++i) {
    const char c = svg[i];
    if (c == '<') inTag = true;
    if (inTag) {
      if (c == '>') inTag = false;
      continue;
    }
    if (svg.compare(i, 3, "&#x") == 0) {
      const std::size_t end = svg.find(';', i);
      if (end == std::string::npos) break;
      const unsigned long code = std::stoul(svg.substr(i + 3, end - i - 3), nullptr, 16);
      if (code < 0x80) text += static_cast<char>(code);
      i = end;
      continue;
    }
    if (c != '\n' && c != ' ') text += c;
  }
  return text;
}

TEST(SweepClosedLoop, TheClosedLoopReachesTheTargetThatTheOpenLoopMissesByTheEfficiency) {
  const fs::path dir =
      fs::temp_directory_path() / ("ballcloth-sweep-closed-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  // 16 cycles: the loop measures the first cycle, ramps the circle over the second, and the rest
  // run at the corrected circle, so the run's mean spin is within a few per cent of the target
  // (measured 0.95 of it at 2 and 5 deg/s; 0.91 with 8 cycles, where the first two weigh more).
  // Open loop: 0.69.
  const std::vector<std::string> args = {
      BALLCLOTH_CLI_PATH, "sweep",     "--simulated",       "--spin-efficiency", "0.7",
      "--spin-deg-s",     "2,5",       "--repeats",         "1",                 "--cycles",
      "16",                "--closed-loop", "both",          "--out",             dir.string()};
  ChildResult r;
  runChildProcesses({{args}}, 1, [&](std::size_t, const ChildResult& result) {
    r = result;
    return true;
  });
  ASSERT_TRUE(r.succeeded()) << r.err;

  const device::SweepCsv csv = device::readSweepCsv(dir / "sweep.csv");
  ASSERT_TRUE(csv.ok) << csv.error;
  ASSERT_EQ(csv.rows.size(), 4U);
  int open = 0;
  int closed = 0;
  for (const device::SweepRow& row : csv.rows) {
    const double reached = row.spinDegPerS / row.targetDegPerS;
    SCOPED_TRACE(std::to_string(row.targetDegPerS) + (row.closedLoop ? " closed" : " open") +
                 ": spin / target " + std::to_string(reached));
    std::cout << "target " << row.targetDegPerS << " deg/s, "
              << (row.closedLoop ? "closed" : "open") << " loop: spin " << row.spinDegPerS
              << " deg/s (" << reached << " of the target)\n";
    if (row.closedLoop) {
      ++closed;
      EXPECT_NEAR(reached, 1.0, kClosedLoopTolerance);
    } else {
      ++open;
      EXPECT_NEAR(reached, kSpinEfficiency, kOpenLoopTolerance);
    }
  }
  EXPECT_EQ(open, 2);
  EXPECT_EQ(closed, 2);
  // Each target: the closed loop is the closer of the two.
  for (double target : {2.0, 5.0}) {
    double openError = -1.0;
    double closedError = -1.0;
    for (const device::SweepRow& row : csv.rows) {
      if (row.targetDegPerS != target) continue;
      (row.closedLoop ? closedError : openError) = std::abs(row.spinDegPerS - target);
    }
    EXPECT_LT(closedError, openError) << target;
  }

  // Both series in the legend of both figures.
  for (const char* name : {"sweep_spin.svg", "sweep_radius.svg"}) {
    const std::string text = svgText(fileText(dir / name));
    EXPECT_NE(text.find("open loop: mean, min-max"), std::string::npos) << name << ": " << text;
    EXPECT_NE(text.find("closed loop: mean, min-max"), std::string::npos) << name << ": " << text;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ballcloth::cli
