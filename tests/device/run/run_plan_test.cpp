#include "device/run/run_plan.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "model/equilibrium_solver.h"
#include "model/number_text.h"
#include "model/spin_plan.h"

namespace ballcloth::device {
namespace {

RunPlan spin(InverseKind inverse, double degPerS = 30.0, double fHz = 1.1) {
  RunPlan p;
  p.spinDegPerS = degPerS;
  p.fHz = fHz;
  p.inverse = inverse;
  return p;
}

TEST(RunPlan, JsonCarriesTheInverse) {
  for (InverseKind k : {InverseKind::kLinear, InverseKind::kExact}) {
    RunPlan p = spin(k);
    p.exactPoints = 128;
    const nlohmann::json j = toJson(p);
    EXPECT_EQ(j.at("inverse").get<std::string>(), std::string(toString(k)));
    const RunPlan back = runPlanFromJson(j);
    EXPECT_EQ(back.inverse, k);
    EXPECT_EQ(back.exactPoints, k == InverseKind::kExact ? 128 : 256);
  }
  // Sessions recorded before the choice existed are linear.
  const RunPlan old = runPlanFromJson({{"kind", "spin"}, {"f_hz", 0.5}, {"spin_deg_s", 20.0}});
  EXPECT_EQ(old.inverse, InverseKind::kLinear);
  EXPECT_THROW(runPlanFromJson({{"kind", "spin"}, {"f_hz", 0.5}, {"spin_deg_s", 20.0},
                                {"inverse", "cubic"}}),
               std::invalid_argument);
  EXPECT_EQ(inverseKindFromString("exact"), InverseKind::kExact);
  EXPECT_FALSE(inverseKindFromString("Exact").has_value());
}

TEST(RunPlan, ValidatesTheExactPointCount) {
  RunPlan p = spin(InverseKind::kExact);
  p.exactPoints = 4;
  ASSERT_TRUE(validate(p).has_value());
  EXPECT_NE(validate(p)->find("8 to 4096 points"), std::string::npos) << *validate(p);
  p.inverse = InverseKind::kLinear;  // ignored for the linear inverse
  EXPECT_FALSE(validate(p).has_value());
}

// The exact plan's input lands on the reference (cold equilibrium solves); the linear one misses.
TEST(RunPlan, ExactSpinInputDrawsTheReferenceCircle) {
  const model::Params params;
  const model::LinearMap map = model::fitLinearMap(params).map;
  const ResolvedPlan exact = resolvePlan(spin(InverseKind::kExact), map, params, 25.0);
  const ResolvedPlan linear = resolvePlan(spin(InverseKind::kLinear), map, params, 25.0);
  ASSERT_TRUE(exact.ok) << exact.error;
  ASSERT_TRUE(linear.ok) << linear.error;
  ASSERT_TRUE(exact.exact.has_value());
  EXPECT_FALSE(linear.exact.has_value());
  EXPECT_EQ(exact.periodS, linear.periodS);
  EXPECT_NEAR(exact.reference.amplitudeMm, 11.9, 0.01);
  const model::EquilibriumSolver solver(params);
  for (double t : {0.05, 0.31, 0.77}) {
    const model::Equilibrium e = solver.solve(exact.inputAt(t));
    const model::Equilibrium l = solver.solve(linear.inputAt(t));
    ASSERT_TRUE(e.ok() && l.ok());
    EXPECT_LT((e.Xc - exact.referenceAt(t)).norm(), 1e-4);
    EXPECT_GT((l.Xc - linear.referenceAt(t)).norm(), 0.05);
  }
}

TEST(RunPlan, ExactChecksTravelOnItsInput) {
  const model::Params params;
  const model::LinearMap map = model::fitLinearMap(params).map;
  const ResolvedPlan tight = resolvePlan(spin(InverseKind::kExact), map, params, 10.0);
  EXPECT_FALSE(tight.ok);
  EXPECT_NE(tight.error.find("beyond the travel limit of 10 mm"), std::string::npos) << tight.error;
  const ResolvedPlan off = resolvePlan(spin(InverseKind::kExact, 400.0, 0.3), map, params, 100.0);
  EXPECT_FALSE(off.ok);
  EXPECT_NE(off.error.find("exact inverse: no exact inverse"), std::string::npos) << off.error;
}

// A RunPlan as it comes is the worked example of docs/model.md section 6: on the bench geometry it
// fits the travel and the fingers' speed with no caveat, so a new user's first Start runs.
TEST(RunPlan, TheDefaultPlanFitsWithoutAWarning) {
  const RunPlan plan;
  EXPECT_EQ(plan.kind, PlanKind::kSpin);
  EXPECT_EQ(plan.spinDegPerS, 10.0);
  EXPECT_EQ(plan.fHz, 0.5);
  const model::Params params;
  const model::LinearMap map = model::fitLinearMap(params).map;
  const ResolvedPlan r = resolvePlan(plan, map, params, 20.0);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_FALSE(r.travel);
  EXPECT_TRUE(r.input->fits());
  const model::SpinRequest request = spinRequest(plan, map, params, 20.0);
  const model::SpinPlan spin = model::planSpin(request);
  EXPECT_TRUE(spin.fits);
  EXPECT_LE(spin.peakSpeedMmPerS, request.maxSpeedMmPerS);
  // Its one note: C = 10.14 mm is just past the linear map's 10 mm (nothing about travel or speed).
  ASSERT_EQ(spin.warnings.size(), 1u);
  EXPECT_EQ(spin.warnings.front().code, model::SpinWarningCode::kBeyondLinearMap);
}

// The travel message writes numbers as a person does, and carries the case as data for the GUI.
TEST(RunPlan, ASpinBeyondTheTravelSaysSoInPlainNumbers) {
  const model::Params params;
  const model::LinearMap map = model::fitLinearMap(params).map;
  const ResolvedPlan r = resolvePlan(spin(InverseKind::kLinear, 30.0, 0.5), map, params, 20.0);
  ASSERT_FALSE(r.ok);
  ASSERT_TRUE(r.travel);
  EXPECT_EQ(r.travel->code, model::SpinWarningCode::kExceedsTravel);
  EXPECT_EQ(r.error, "the spin of 30 deg/s at f = 0.5 Hz needs a finger amplitude of " +
                         model::mmText(r.travel->PMm) + " mm, beyond the travel of 20.0 mm; f >= " +
                         model::numberText(r.travel->fMinHz) + " Hz fits");
  EXPECT_NEAR(r.travel->PMm, 29.0, 0.5);
}

}  // namespace
}  // namespace ballcloth::device
