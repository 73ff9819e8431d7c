#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "model/equilibrium_solver.h"
#include "model/orbit.h"
#include "tests/app/cli/run_cli_support.h"

namespace ballcloth::cli {
namespace {

constexpr double kPi = std::numbers::pi;

CliResult run(std::vector<std::string> args) {
  args.insert(args.begin(), "orbit");
  return runCliCapture(args);
}

struct Row {
  double t, X, Y, z1, z2;
};

std::vector<Row> parseCsv(const std::string& text, std::string& header) {
  std::istringstream in(text);
  std::getline(in, header);
  std::vector<Row> rows;
  std::string line;
  while (std::getline(in, line)) {
    Row r{};
    char c1, c2, c3, c4;
    std::istringstream l(line);
    l >> r.t >> c1 >> r.X >> c2 >> r.Y >> c3 >> r.z1 >> c4 >> r.z2;
    EXPECT_TRUE(l && c1 == ',' && c2 == ',' && c3 == ',' && c4 == ',') << line;
    rows.push_back(r);
  }
  return rows;
}

TEST(OrbitCommand, WritesTheReferenceOrbitAsCsv) {
  const CliResult r = run({"--type", "ellipse", "--param", "0.6666666667", "--f", "0.5",
                           "--seconds", "2", "--rate-hz", "25"});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  std::string header;
  const auto rows = parseCsv(r.out, header);
  EXPECT_EQ(header, "t_s,Xcr_mm,Ycr_mm,z1_mm,z2_mm");
  ASSERT_EQ(rows.size(), 51u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double t = i / 25.0;
    EXPECT_NEAR(rows[i].t, t, 1e-12);
    // docs/model.md section 7 (b), 10 mm amplitude.
    EXPECT_NEAR(rows[i].X, 10 * std::sin(2 * kPi * 0.5 * t - kPi / 2), 1e-8);
    EXPECT_NEAR(rows[i].Y, 10 * 0.6666666667 * std::sin(2 * kPi * 0.5 * t), 1e-8);
  }
  EXPECT_TRUE(r.err.empty()) << r.err;
}

// The independent check of the planned input: solving the full equilibrium model at each planned
// (z1, z2) puts the ball on the reference to within the linear map's accuracy (docs/model.md
// section 4: good for |Xc0| <= 10 mm; measured 0.14 mm worst at 5 mm, 0.43 mm at 10 mm).
TEST(OrbitCommand, PlannedInputPutsTheBallOnTheReference) {
  const CliResult r =
      run({"--type", "circle", "--amplitude", "5", "--seconds", "2", "--rate-hz", "10"});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  std::string header;
  const auto rows = parseCsv(r.out, header);
  ASSERT_EQ(rows.size(), 21u);
  const model::EquilibriumSolver solver{model::Params{}};
  for (const Row& row : rows) {
    const model::Equilibrium e = solver.solve(Eigen::Vector2d(row.z1, row.z2));
    ASSERT_TRUE(e.ok()) << e.reason;
    EXPECT_LT((e.Xc - Eigen::Vector2d(row.X, row.Y)).norm(), 0.25) << "t=" << row.t;
  }
}

TEST(OrbitCommand, EveryOrbitTypeRuns) {
  for (const char* type : {"line", "ellipse", "lissajous", "circle"}) {
    const CliResult r =
        run({"--type", type, "--param", "1.5", "--seconds", "1", "--rate-hz", "100"});
    EXPECT_EQ(r.status, kExitOk) << type << ": " << r.err;
    std::string header;
    EXPECT_EQ(parseCsv(r.out, header).size(), 101u) << type;
  }
}

TEST(OrbitCommand, WarnsOnStderrBeyondTheTravelLimit) {
  const CliResult r = run({"--type", "line", "--param", "1.5707963", "--amplitude", "40",
                           "--seconds", "0.5", "--rate-hz", "10"});
  ASSERT_EQ(r.status, kExitOk);
  EXPECT_NE(r.err.find("travel limit"), std::string::npos) << r.err;
  std::string header;
  EXPECT_EQ(parseCsv(r.out, header).size(), 6u);  // stdout stays clean CSV
}

TEST(OrbitCommand, BadArgumentsExitWithUsage) {
  const auto expectUsage = [](std::vector<std::string> args, const std::string& says) {
    const CliResult r = run(std::move(args));
    EXPECT_EQ(r.status, kExitUsage);
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  };
  expectUsage({"--type", "square"}, "square");
  expectUsage({}, "--type");
  expectUsage({"--type", "circle", "--f", "0"}, "frequency");
  expectUsage({"--type", "lissajous", "--param", "-1"}, "kappa");
  expectUsage({"--type", "circle", "--amplitude", "-2"}, "amplitude");
  expectUsage({"--type", "circle", "--rate-hz", "0"}, "sample rate");
  expectUsage({"--type", "circle", "--seconds", "-1"}, "duration");
  expectUsage({"--type", "circle", "--R", "0"}, "R");
  expectUsage({"--type", "circle", "--z-limit", "0"}, "travel limit");
}

}  // namespace
}  // namespace ballcloth::cli
