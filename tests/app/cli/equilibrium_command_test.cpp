#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "device/simulation/physics_settings.h"
#include "model/equilibrium_solver.h"
#include "tests/app/cli/run_cli_support.h"

namespace ballcloth::cli {
namespace {

CliResult run(std::vector<std::string> args) {
  args.insert(args.begin(), "equilibrium");
  return runCliCapture(args);
}

std::vector<double> numbers(const nlohmann::json& j) { return j.get<std::vector<double>>(); }

TEST(EquilibriumCommand, JsonCarriesTheWholeSolution) {
  const CliResult r =
      run({"--a", "75", "--A", "150", "--R", "30", "--z1", "5", "--z2", "-3", "--json"});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j.at("ok").get<bool>());
  const model::Equilibrium e = model::EquilibriumSolver(model::Params{}).solve({5, -3});
  ASSERT_TRUE(e.ok());
  const auto Xc = numbers(j.at("Xc"));
  const auto xG = numbers(j.at("xG"));
  ASSERT_EQ(Xc.size(), 2u);
  ASSERT_EQ(xG.size(), 3u);
  ASSERT_EQ(numbers(j.at("l")).size(), 3u);
  ASSERT_EQ(numbers(j.at("gamma")).size(), 3u);
  // JSON keeps doubles to round-trip precision.
  EXPECT_EQ(Xc[0], e.Xc.x());
  EXPECT_EQ(Xc[1], e.Xc.y());
  EXPECT_EQ(xG[2], e.xG.z());
  EXPECT_EQ(numbers(j.at("l"))[2], e.l[2]);
  EXPECT_EQ(numbers(j.at("gamma"))[0], e.gamma[0]);
  EXPECT_EQ(j.at("iterations").get<int>(), e.iterations);
  EXPECT_LT(j.at("max_residual_mm").get<double>(), 1e-9);
  // Raising z1 and lowering z2 both push the ball towards +x.
  EXPECT_GT(Xc[0], 0.0);
}

TEST(EquilibriumCommand, Z3MovesTheSymmetricInput) {
  const CliResult r = run({"--z1", "4", "--z2", "4", "--z3", "4", "--json"});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  const auto Xc = numbers(nlohmann::json::parse(r.out).at("Xc"));
  EXPECT_NEAR(Xc[0], 0.0, 1e-9);
  EXPECT_NEAR(Xc[1], 0.0, 1e-9);
}

TEST(EquilibriumCommand, PrintsForAPerson) {
  const CliResult r = run({"--z1", "0", "--z2", "0"});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  EXPECT_NE(r.out.find("contact point Xc      (0.000, 0.000) mm"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ball centre xG"), std::string::npos);
  EXPECT_NE(r.out.find(" rad"), std::string::npos);
  EXPECT_NE(r.out.find("Newton iterations"), std::string::npos);
}

TEST(EquilibriumCommand, NoEquilibriumExitsWithThree) {
  const CliResult r = run({"--z1", "60", "--z2", "0", "--json"});
  EXPECT_EQ(r.status, kExitNoEquilibrium);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j.at("ok").get<bool>());
  EXPECT_NE(j.at("error").get<std::string>().find("strand 1 would be slack"), std::string::npos);
  EXPECT_NE(r.err.find("no equilibrium"), std::string::npos);
  const CliResult text = run({"--z1", "1000", "--z2", "0"});
  EXPECT_EQ(text.status, kExitNoEquilibrium);
  EXPECT_TRUE(text.out.empty());
  EXPECT_NE(text.err.find("2A = 300 mm"), std::string::npos) << text.err;
}

TEST(EquilibriumCommand, BadArgumentsExitWithTwo) {
  CliResult r = run({"--R", "0", "--z1", "0", "--z2", "0", "--json"});
  EXPECT_EQ(r.status, kExitUsage);
  EXPECT_NE(r.err.find("R (ball radius) must be > 0 mm (got 0)"), std::string::npos) << r.err;
  EXPECT_FALSE(nlohmann::json::parse(r.out).at("ok").get<bool>());
  r = run({"--a", "160", "--z1", "0", "--z2", "0"});
  EXPECT_EQ(r.status, kExitUsage);
  EXPECT_NE(r.err.find("cannot hold the ball"), std::string::npos) << r.err;
  r = run({"--z1", "0"});  // --z2 is required
  EXPECT_EQ(r.status, kExitUsage);
  r = run({"--z1", "abc", "--z2", "0"});
  EXPECT_EQ(r.status, kExitUsage);
  r = run({"--z1", "nan", "--z2", "0"});
  EXPECT_EQ(r.status, kExitUsage);
}

TEST(EquilibriumCommand, HasHelp) {
  const CliResult r = run({"--help"});
  EXPECT_EQ(r.status, kExitOk);
  EXPECT_NE(r.out.find("--z1"), std::string::npos);
  EXPECT_NE(r.out.find("--z3"), std::string::npos);
  EXPECT_NE(r.out.find("--json"), std::string::npos);
}

// The built program keeps the exit-status contract that scripts see.
TEST(EquilibriumCommand, TheProgramExitsWithTheContractStatuses) {
  const auto status = [](const std::string& args) {
    const std::string command =
        std::string(BALLCLOTH_CLI_PATH) + " equilibrium " + args + " > /dev/null 2>&1";
    const int raw = std::system(command.c_str());
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  };
  EXPECT_EQ(status("--z1 1 --z2 2 --json"), kExitOk);
  EXPECT_EQ(status("--z1 60 --z2 0 --json"), kExitNoEquilibrium);
  EXPECT_EQ(status("--z1 1 --z2 2 --R -1"), kExitUsage);
}

}  // namespace
}  // namespace ballcloth::cli

namespace ballcloth::cli {
namespace {

TEST(EquilibriumCommand, PhysicsSettlesTheBallBesideTheModel) {
  const CliResult r = run({"--z1", "10", "--z2", "0", "--physics", "--json"});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j.at("ok").get<bool>());
  EXPECT_EQ(j.at("plant"), "physics");
  const auto Xc = numbers(j.at("Xc"));
  const auto xG = numbers(j.at("xG"));
  ASSERT_EQ(Xc.size(), 2u);
  ASSERT_EQ(xG.size(), 3u);
  EXPECT_GT(j.at("settle_s").get<double>(), 0.0);
  EXPECT_GE(j.at("stretch_pct").get<double>(), 0.0);
  EXPECT_LT(j.at("stretch_pct").get<double>(), 5.0);
  EXPECT_NE(j.at("note").get<std::string>().find("a model, not data"), std::string::npos);
  // Within 2.5 mm of the model's contact point and in its direction (docs/model.md).
  const model::Equilibrium e = model::EquilibriumSolver(model::Params{}).solve({10, 0});
  const Eigen::Vector2d physics(Xc[0], Xc[1]);
  EXPECT_LT((physics - e.Xc).norm(), 2.5);
  EXPECT_GT(physics.normalized().dot(e.Xc.normalized()), std::cos(10.0 * M_PI / 180.0));
  EXPECT_EQ(numbers(j.at("model").at("Xc"))[0], e.Xc.x());
  EXPECT_EQ(j.at("settings").at("lattice_divisions"), device::PhysicsSettings{}.latticeDivisions);
}

TEST(EquilibriumCommand, PhysicsPrintsForAPersonAndSaysItIsAModel) {
  const CliResult r = run({"--z1", "0", "--z2", "0", "--physics", "--physics-preset", "coarse"});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  EXPECT_NE(r.out.find("Physics bench at rest"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("a model, not data"), std::string::npos) << r.out;
}

TEST(EquilibriumCommand, PhysicsRefusesBadSettingsAndInputsByName) {
  CliResult r =
      run({"--z1", "0", "--z2", "0", "--physics", "--physics-timestep-s", "0.1", "--json"});
  EXPECT_EQ(r.status, kExitUsage);
  EXPECT_NE(r.out.find("--physics-timestep-s"), std::string::npos) << r.out;
  r = run({"--z1", "0", "--z2", "0", "--physics-timestep-s", "0.0005"});
  EXPECT_EQ(r.status, kExitUsage);
  EXPECT_NE(r.err.find("needs --physics"), std::string::npos) << r.err;
  r = run({"--z1", "0", "--z2", "0", "--physics", "--physics-preset", "finest"});
  EXPECT_EQ(r.status, kExitUsage);
  EXPECT_NE(r.err.find("--physics-preset"), std::string::npos) << r.err;
  // No equilibrium of the model to start from: the model's exit status.
  r = run({"--z1", "150", "--z2", "-150", "--physics", "--json"});
  EXPECT_EQ(r.status, kExitNoEquilibrium) << r.out << r.err;
}

}  // namespace
}  // namespace ballcloth::cli
