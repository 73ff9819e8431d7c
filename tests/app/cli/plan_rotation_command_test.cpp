#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "tests/app/cli/run_cli_support.h"

namespace ballcloth::cli {
namespace {

constexpr double kPi = std::numbers::pi;

CliResult run(std::vector<std::string> args) {
  args.insert(args.begin(), "plan-rotation");
  return runCliCapture(args);
}

// The numbers of docs/model.md section 6 worked out here by hand for R = 30, k = 1.6,
// 30 deg/s at 0.5 Hz: w = 1/6, C = 30 sqrt(1/36 + 1/3) = 5 sqrt(13), P = 2 C / (sqrt3 k).
TEST(PlanRotationCommand, JsonCarriesThePlan) {
  const CliResult r =
      run({"--R", "30", "--k", "1.6", "--omega-deg", "30", "--f", "0.5", "--cycles", "1", "--json"});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j.at("ok").get<bool>());
  const double C = 5.0 * std::sqrt(13.0);
  EXPECT_NEAR(j.at("C_mm").get<double>(), C, 1e-12);
  EXPECT_NEAR(j.at("P_mm").get<double>(), 2 * C / (std::sqrt(3.0) * 1.6), 1e-12);
  EXPECT_NEAR(j.at("Rc_mm").get<double>(), 30 * C / std::hypot(30.0, C), 1e-12);
  EXPECT_NEAR(j.at("phase1_rad").get<double>(), 5 * kPi / 6, 1e-12);
  EXPECT_NEAR(j.at("phase2_rad").get<double>(), 7 * kPi / 6, 1e-12);
  EXPECT_NEAR(j.at("dtheta_deg_per_cycle").get<double>(), 60.0, 1e-10);
  EXPECT_NEAR(j.at("axis_tilt_deg").get<double>(), std::atan(C / 30) * 180 / kPi, 1e-12);
  EXPECT_TRUE(j.at("travel").at("fits").get<bool>());
  EXPECT_EQ(j.at("travel").at("z_limit_mm").get<double>(), 20.0);
  // The simulation rolls the ball round the circle: one cycle turns it 60 deg about n_r(0).
  const auto& sim = j.at("simulated");
  EXPECT_NEAR(sim.at("angle_deg").get<double>(), 60.0, 1e-4);
  EXPECT_NEAR(sim.at("mean_rate_deg_s").get<double>(), 30.0, 1e-4);
  const auto axis = sim.at("axis").get<std::vector<double>>();
  ASSERT_EQ(axis.size(), 3u);
  EXPECT_NEAR(axis[0], C / std::hypot(C, 30.0), 1e-6);
  EXPECT_NEAR(axis[1], 0.0, 1e-6);
  EXPECT_NEAR(axis[2], 30.0 / std::hypot(C, 30.0), 1e-6);
}

// With only k, the plan is the default of the GUI and `run`: docs/model.md's worked example,
// 10 deg/s at 0.5 Hz over four cycles, which turns the ball 80 deg about (0.32, 0, 0.95) and fits
// the travel and the fingers' speed.
TEST(PlanRotationCommand, TheDefaultIsThePapersWorkedExample) {
  const CliResult r = run({"--k", "0.72", "--json"});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("omega_deg_s").get<double>(), 10.0);
  EXPECT_EQ(j.at("f_hz").get<double>(), 0.5);
  EXPECT_TRUE(j.at("travel").at("fits").get<bool>());
  EXPECT_LE(j.at("travel").at("peak_speed_mm_s").get<double>(),
            j.at("travel").at("speed_limit_mm_s").get<double>());
  // Its one note: C = 10.14 mm is just past the linear map's 10 mm; nothing on travel or speed.
  ASSERT_EQ(j.at("warnings").size(), 1u) << j.at("warnings").dump();
  EXPECT_NE(j.at("warnings").dump().find("linear map"), std::string::npos) << j.at("warnings").dump();
  const auto& sim = j.at("simulated");
  EXPECT_EQ(sim.at("cycles").get<int>(), 4);
  EXPECT_NEAR(sim.at("angle_deg").get<double>(), 80.0, 1e-3);
  const auto axis = sim.at("axis").get<std::vector<double>>();
  ASSERT_EQ(axis.size(), 3u);
  EXPECT_NEAR(axis[0], 0.32, 0.005);
  EXPECT_NEAR(axis[1], 0.0, 1e-6);
  EXPECT_NEAR(axis[2], 0.95, 0.005);
  const CliResult text = run({"--k", "0.72"});
  const std::size_t warning = text.out.find("warning:");
  ASSERT_NE(warning, std::string::npos) << text.out;
  EXPECT_NE(text.out.find("linear map", warning), std::string::npos) << text.out;
  EXPECT_EQ(text.out.find("warning:", warning + 1), std::string::npos) << text.out;
}

TEST(PlanRotationCommand, SimulatesSeveralCycles) {
  const CliResult r =
      run({"--k", "1.6", "--omega-deg", "20", "--f", "0.5", "--cycles", "7", "--json"});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  const auto sim = nlohmann::json::parse(r.out).at("simulated");
  EXPECT_EQ(sim.at("cycles").get<int>(), 7);
  EXPECT_NEAR(sim.at("angle_deg").get<double>(), 7 * 40.0, 1e-3);  // 40 deg per cycle
  EXPECT_NEAR(sim.at("mean_rate_deg_s").get<double>(), 20.0, 1e-4);
  EXPECT_NEAR(sim.at("net_angle_deg").get<double>(), 80.0, 1e-3);  // 280 deg = -80 deg
}

TEST(PlanRotationCommand, ReportsTheTradeoffWhenPDoesNotFit) {
  const CliResult r = run({"--k", "0.72", "--omega-deg", "60", "--f", "0.5", "--json"});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const auto& travel = j.at("travel");
  EXPECT_FALSE(travel.at("fits").get<bool>());
  EXPECT_GT(j.at("P_mm").get<double>(), 20.0);
  // f_min from P(f) = 20 mm solved by hand: w = sqrt(1 + c^2) - 1, c = k 20 / (R * 2/sqrt3).
  const double c = 0.72 * 20.0 / (30.0 * 2.0 / std::sqrt(3.0));
  const double fMin = (60.0 * kPi / 180) / (2 * kPi * (std::sqrt(1 + c * c) - 1));
  EXPECT_NEAR(travel.at("f_min_hz").get<double>(), fMin, 1e-9);
  bool sawMin = false;
  for (const auto& pt : travel.at("tradeoff")) {
    const double f = pt.at("f_hz").get<double>();
    EXPECT_EQ(pt.at("fits").get<bool>(), f >= fMin * (1 - 1e-12)) << f;
    if (std::abs(f - fMin) < 1e-12) {
      sawMin = true;
      EXPECT_NEAR(pt.at("P_mm").get<double>(), 20.0, 1e-9);
    }
  }
  EXPECT_TRUE(sawMin);
  ASSERT_FALSE(j.at("warnings").empty());
  EXPECT_NE(j.at("warnings")[0].get<std::string>().find("travel limit"), std::string::npos);
}

// A fitted B from `fit` (row-major): the two fingers get their own amplitudes,
// P_i = (C / k) |row i of B^-1|, computed here with Eigen's inverse.
TEST(PlanRotationCommand, TakesAFittedB) {
  Eigen::Matrix2d B;
  B << 0.867783, -0.867783, 0.496944, 0.506944;
  const CliResult r = run({"--k", "0.72", "--omega-deg", "10", "--B", "0.867783", "-0.867783",
                           "0.496944", "0.506944", "--json"});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const double C = j.at("C_mm").get<double>();
  const Eigen::Matrix2d M = B.inverse();
  const auto P = j.at("amplitudes_mm").get<std::vector<double>>();
  ASSERT_EQ(P.size(), 2u);
  EXPECT_NEAR(P[0], C / 0.72 * M.row(0).norm(), 1e-9);
  EXPECT_NEAR(P[1], C / 0.72 * M.row(1).norm(), 1e-9);
  EXPECT_GT(std::abs(P[0] - P[1]), 0.01);
  EXPECT_NEAR(j.at("P_mm").get<double>(), std::max(P[0], P[1]), 1e-12);
  EXPECT_NEAR(j.at("B")[1][1].get<double>(), 0.506944, 1e-15);

  const CliResult three = run({"--k", "0.72", "--omega-deg", "10", "--B", "1", "0", "0"});
  EXPECT_EQ(three.status, kExitUsage);
  const CliResult singular = run({"--k", "0.72", "--omega-deg", "10", "--B", "1", "1", "1", "1"});
  EXPECT_EQ(singular.status, kExitUsage);
  EXPECT_NE(singular.err.find("invertible"), std::string::npos) << singular.err;
}

// Failures keep the --json contract: {"ok": false, "error": ...} on stdout as well.
TEST(PlanRotationCommand, JsonFailureIsAnObject) {
  const CliResult r = run({"--R", "0", "--k", "1", "--omega-deg", "30", "--json"});
  EXPECT_EQ(r.status, kExitUsage);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j.at("ok").get<bool>());
  EXPECT_NE(j.at("error").get<std::string>().find("radius R"), std::string::npos);
}

TEST(PlanRotationCommand, PrintsTheFactsForAPerson) {
  const CliResult r = run({"--k", "0.72", "--omega-deg", "60", "--f", "0.5"});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  for (const char* fact : {"contact circle C", "Rc =", "per revolution", "phase", "DOES NOT FIT",
                           "lowest f", "trade-off", "simulated rolling", "warning:"}) {
    EXPECT_NE(r.out.find(fact), std::string::npos) << fact << "\n" << r.out;
  }
}

TEST(PlanRotationCommand, BadArgumentsExitWithUsage) {
  const auto expectUsage = [](std::vector<std::string> args, const std::string& says) {
    const CliResult r = run(std::move(args));
    EXPECT_EQ(r.status, kExitUsage);
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
  };
  expectUsage({"--R", "0", "--k", "1", "--omega-deg", "30"}, "radius R");
  expectUsage({"--R", "-5", "--k", "1", "--omega-deg", "30"}, "radius R");
  expectUsage({"--k", "0", "--omega-deg", "30"}, "gain k");
  expectUsage({"--k", "1", "--omega-deg", "30", "--f", "0"}, "frequency f");
  expectUsage({"--k", "1", "--omega-deg", "30", "--f", "-1"}, "frequency f");
  expectUsage({"--k", "1", "--omega-deg", "inf"}, "finite");
  expectUsage({"--k", "1", "--omega-deg", "-3"}, ">= 0");
  expectUsage({"--k", "1", "--omega-deg", "30", "--cycles", "0"}, "--cycles");
  expectUsage({"--omega-deg", "30"}, "--k");
  expectUsage({"--k", "one", "--omega-deg", "30"}, "--k");
}

// The large circle of docs/model.md 6.4 (C = 11.9 mm at 30 deg/s, 1.1 Hz) with the bench's fitted
// map: the linear input misses the circle by millimetres, the exact one by the interpolation error.
TEST(PlanRotationCommand, ExactInverseReportsItsInputAndError) {
  const CliResult r = run({"--k", "0.7204", "--B", "0.8678", "-0.8678", "0.4969", "0.4969",
                           "--omega-deg", "30", "--f", "1.1", "--exact", "--json"});
  ASSERT_EQ(r.status, kExitOk) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j.at("C_mm").get<double>(), 11.9, 0.01);
  const auto& exact = j.at("exact");
  EXPECT_EQ(exact.at("points").get<int>(), 256);
  EXPECT_LT(exact.at("max_contact_error_mm").get<double>(), 1e-4);
  EXPECT_LT(exact.at("max_input_error_mm").get<double>(), 1e-4);
  EXPECT_GT(exact.at("linear_contact_error_mm").get<double>(), 0.5);
  const auto peak = exact.at("peak_mm").get<std::vector<double>>();
  ASSERT_EQ(peak.size(), 2u);
  EXPECT_EQ(exact.at("fits").get<bool>(), std::max(peak[0], peak[1]) <= 20.0);
  // The exact input differs from the linear sinusoids by more than rounding.
  EXPECT_GT(std::abs(peak[0] - j.at("amplitudes_mm")[0].get<double>()), 0.1);

  const CliResult text = run({"--k", "0.7204", "--B", "0.8678", "-0.8678", "0.4969", "0.4969",
                              "--omega-deg", "30", "--f", "1.1", "--exact", "--exact-points",
                              "64"});
  ASSERT_EQ(text.status, kExitOk) << text.err;
  EXPECT_NE(text.out.find("exact inverse, 64 points per period"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("the linear input misses the circle by up to"), std::string::npos);
}

TEST(PlanRotationCommand, ExactInverseFailuresSayWhy) {
  // 400 deg/s at 0.3 Hz asks for a circle far off the cloth.
  const CliResult far = run({"--k", "0.72", "--omega-deg", "400", "--f", "0.3", "--exact"});
  EXPECT_EQ(far.status, kExitNoEquilibrium) << far.err;
  EXPECT_NE(far.err.find("exact inverse: no exact inverse at t = 0 s"), std::string::npos)
      << far.err;
  const CliResult few = run({"--k", "0.72", "--omega-deg", "30", "--exact", "--exact-points", "4"});
  EXPECT_EQ(few.status, kExitUsage);
  EXPECT_NE(few.err.find("--exact-points"), std::string::npos) << few.err;
  const CliResult geometry = run({"--k", "0.72", "--omega-deg", "30", "--exact", "--a", "0"});
  EXPECT_EQ(geometry.status, kExitUsage);
  EXPECT_NE(geometry.err.find("a (fingertip"), std::string::npos) << geometry.err;
}

TEST(PlanRotationCommand, HasHelp) {
  const CliResult r = run({"--help"});
  EXPECT_EQ(r.status, kExitOk);
  EXPECT_NE(r.out.find("--omega-deg"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace ballcloth::cli
