#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "model/linear_map.h"
#include "tests/app/cli/run_cli_support.h"

namespace ballcloth::cli {
namespace {

CliResult run(std::vector<std::string> args) {
  args.insert(args.begin(), "fit");
  return runCliCapture(args);
}

TEST(FitCommand, JsonCarriesTheFit) {
  const CliResult r = run({"--a", "75", "--A", "150", "--R", "30", "--json"});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const model::LinearFit f = model::fitLinearMap(model::Params{});
  EXPECT_NEAR(j.at("k").get<double>(), f.map.k, 1e-12);
  const auto B = j.at("B").get<std::vector<std::vector<double>>>();
  ASSERT_EQ(B.size(), 2u);
  EXPECT_NEAR(B[0][0], std::sqrt(3.0) / 2, 0.005);
  EXPECT_NEAR(B[0][1], -std::sqrt(3.0) / 2, 0.005);
  EXPECT_NEAR(B[1][0], 0.5, 0.005);
  EXPECT_NEAR(B[1][1], 0.5, 0.005);
  EXPECT_NEAR(B[1][0], f.map.B(1, 0), 1e-12);
  EXPECT_NEAR(j.at("rmse_mm").get<double>(), f.rmseMm, 1e-12);
  EXPECT_EQ(j.at("inputs").get<int>(), 121);
  EXPECT_EQ(j.at("solved").get<int>(), 121);
  EXPECT_GT(j.at("seconds").get<double>(), 0.0);
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST(FitCommand, GridOptionsChangeTheGrid) {
  const CliResult r = run({"--range", "10", "--step", "2", "--json"});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("inputs").get<int>(), 121);
  const CliResult coarse = run({"--range", "10", "--step", "5", "--json"});
  EXPECT_EQ(nlohmann::json::parse(coarse.out).at("inputs").get<int>(), 25);
}

TEST(FitCommand, PrintsForAPerson) {
  const CliResult r = run({});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  EXPECT_NE(r.out.find("121 of 121 inputs solved"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("k = "), std::string::npos);
  EXPECT_NE(r.out.find("RMSE"), std::string::npos);
  EXPECT_NE(r.out.find(" mm"), std::string::npos);
}

TEST(FitCommand, WarnsAboutInputsWithoutEquilibrium) {
  const CliResult r = run({"--range", "60", "--step", "12", "--json"});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  EXPECT_LT(nlohmann::json::parse(r.out).at("solved").get<int>(), 121);
  EXPECT_NE(r.err.find("have no equilibrium"), std::string::npos);
}

TEST(FitCommand, BadArgumentsExitWithTwo) {
  CliResult r = run({"--step", "3"});
  EXPECT_EQ(r.status, kExitUsage);
  EXPECT_NE(r.err.find("grid step 3 mm must divide"), std::string::npos) << r.err;
  r = run({"--A", "-1", "--json"});
  EXPECT_EQ(r.status, kExitUsage);
  EXPECT_NE(nlohmann::json::parse(r.out).at("error").get<std::string>().find("A (cloth"),
            std::string::npos);
  EXPECT_EQ(run({"--range"}).status, kExitUsage);
  const CliResult help = run({"--help"});
  EXPECT_EQ(help.status, kExitOk);
  EXPECT_NE(help.out.find("--range"), std::string::npos);
}

}  // namespace
}  // namespace ballcloth::cli

namespace ballcloth::cli {
namespace {

// The physics fit on a coarse grid (9 inputs) and the coarse settings, to stay short.
TEST(FitCommand, PhysicsFitsTheSettledPointsBesideTheModelAndShowsProgress) {
  const CliResult r = run({"--physics", "--physics-preset", "coarse", "--range", "10",
                           "--grid-step", "10", "--progress", "--json"});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("plant"), "physics");
  EXPECT_EQ(j.at("inputs").get<int>(), 9);
  EXPECT_EQ(j.at("solved").get<int>(), 9);
  const model::LinearFit model = model::fitLinearMap(model::Params{}, model::Grid{10.0, 10.0});
  EXPECT_EQ(j.at("model").at("k").get<double>(), model.map.k);
  // Its own k, near the model's (the physics' gain is a result, docs/model.md), and the model's B.
  EXPECT_NEAR(j.at("k").get<double>(), model.map.k, 0.3 * model.map.k);
  const auto B = j.at("B").get<std::vector<std::vector<double>>>();
  EXPECT_NEAR(B[1][0], model.map.B(1, 0), 0.05);
  const nlohmann::json& d = j.at("statics_vs_model");
  EXPECT_EQ(d.at("inputs").get<int>(), 9);
  EXPECT_LE(d.at("dXc_mean_mm").get<double>(), d.at("dXc_max_mm").get<double>());
  // The coarse lattice strays further from the model than the default (2.7 mm at a corner of this
  // grid); what it must not do is leave the model's neighbourhood.
  EXPECT_LT(d.at("dXc_max_mm").get<double>(), 5.0);
  EXPECT_GT(d.at("dXc_max_mm").get<double>(), 0.0);
  EXPECT_GT(j.at("cpu_s").get<double>(), 0.0);
  EXPECT_NE(j.at("note").get<std::string>().find("a model, not data"), std::string::npos);
  // Progress on stderr, input by input, ending at the last.
  EXPECT_NE(r.err.find("input 1 of 9"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("input 9 of 9"), std::string::npos) << r.err;
}

TEST(FitCommand, PhysicsOptionsNeedPhysics) {
  CliResult r = run({"--progress"});
  EXPECT_EQ(r.status, kExitUsage);
  EXPECT_NE(r.err.find("--progress needs --physics"), std::string::npos) << r.err;
  r = run({"--physics-solver-iterations", "50"});
  EXPECT_EQ(r.status, kExitUsage);
  EXPECT_NE(r.err.find("--physics-solver-iterations needs --physics"), std::string::npos) << r.err;
  r = run({"--physics", "--physics-solver-iterations", "50.5"});
  EXPECT_EQ(r.status, kExitUsage);
  EXPECT_NE(r.err.find("whole number"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace ballcloth::cli
