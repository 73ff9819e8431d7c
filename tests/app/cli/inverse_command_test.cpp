#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "model/equilibrium_solver.h"
#include "model/linear_map.h"
#include "tests/app/cli/run_cli_support.h"

namespace ballcloth::cli {
namespace {

CliResult run(std::vector<std::string> args) {
  args.insert(args.begin(), "inverse");
  return runCliCapture(args);
}

std::vector<double> numbers(const nlohmann::json& j) { return j.get<std::vector<double>>(); }

TEST(InverseCommand, LinearInverseUsesTheFittedMap) {
  const CliResult r =
      run({"--a", "75", "--A", "150", "--R", "30", "--X", "6", "--Y", "-4", "--json"});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const model::LinearFit f = model::fitLinearMap(model::Params{});
  const Eigen::Vector2d u = f.map.inverse({6, -4});
  const auto ju = numbers(j.at("u"));
  ASSERT_EQ(ju.size(), 2u);
  EXPECT_NEAR(ju[0], u[0], 1e-12);
  EXPECT_NEAR(ju[1], u[1], 1e-12);
  // Xc_achieved is the full model's answer at that u: close to the target, not equal.
  const model::Equilibrium e = model::EquilibriumSolver(model::Params{}).solve(u);
  const auto achieved = numbers(j.at("Xc_achieved"));
  EXPECT_NEAR(achieved[0], e.Xc.x(), 1e-12);
  EXPECT_NEAR(achieved[1], e.Xc.y(), 1e-12);
  EXPECT_LT(j.at("error_mm").get<double>(), 1.0);
  EXPECT_EQ(j.at("method").get<std::string>(), "linear");
}

TEST(InverseCommand, ExactInverseHitsTheTarget) {
  const CliResult r = run({"--X", "6", "--Y", "-4", "--exact", "--json"});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const auto u = numbers(j.at("u"));
  const model::Equilibrium e = model::EquilibriumSolver(model::Params{}).solve({u[0], u[1]});
  ASSERT_TRUE(e.ok());
  EXPECT_NEAR(e.Xc.x(), 6.0, 1e-8);
  EXPECT_NEAR(e.Xc.y(), -4.0, 1e-8);
  const auto achieved = numbers(j.at("Xc_achieved"));
  EXPECT_NEAR(achieved[0], 6.0, 1e-9);
  EXPECT_NEAR(achieved[1], -4.0, 1e-9);
  EXPECT_EQ(j.at("method").get<std::string>(), "exact");
  EXPECT_GT(j.at("iterations").get<int>(), 0);
}

TEST(InverseCommand, PrintsForAPerson) {
  const CliResult r = run({"--X", "0", "--Y", "5", "--exact"});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  EXPECT_NE(r.out.find("Exact inverse for Xc = (0.000, 5.000) mm"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("input u = (z1, z2)"), std::string::npos);
  // By symmetry a target on the y axis needs z1 = z2.
  const nlohmann::json j =
      nlohmann::json::parse(run({"--X", "0", "--Y", "5", "--exact", "--json"}).out);
  const auto u = numbers(j.at("u"));
  EXPECT_NEAR(u[0], u[1], 1e-9);
  EXPECT_GT(u[0], 0.0);
}

TEST(InverseCommand, UnreachableTargetExitsWithThree) {
  const CliResult r = run({"--X", "200", "--Y", "0", "--exact", "--json"});
  EXPECT_EQ(r.status, kExitNoEquilibrium);
  EXPECT_FALSE(nlohmann::json::parse(r.out).at("ok").get<bool>());
  const CliResult linear = run({"--X", "200", "--Y", "0"});
  EXPECT_EQ(linear.status, kExitNoEquilibrium);
  EXPECT_NE(linear.err.find("no equilibrium at the linear inverse"), std::string::npos)
      << linear.err;
}

TEST(InverseCommand, BadArgumentsExitWithTwo) {
  EXPECT_EQ(run({"--X", "1"}).status, kExitUsage);  // --Y is required
  const CliResult r = run({"--R", "-2", "--X", "1", "--Y", "1"});
  EXPECT_EQ(r.status, kExitUsage);
  EXPECT_NE(r.err.find("R (ball radius) must be > 0 mm (got -2)"), std::string::npos);
  EXPECT_EQ(run({"--X", "inf", "--Y", "1"}).status, kExitUsage);
  const CliResult help = run({"--help"});
  EXPECT_EQ(help.status, kExitOk);
  EXPECT_NE(help.out.find("--exact"), std::string::npos);
}

}  // namespace
}  // namespace ballcloth::cli
