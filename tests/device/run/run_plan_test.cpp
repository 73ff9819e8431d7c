#include "device/run/run_plan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "device/hand/safety_limits.h"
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

IdentifiedModel identified(double k, double spinEfficiency) {
  IdentifiedModel id;
  id.map = {k, model::idealB()};
  id.kModel = 0.72;
  id.spinEfficiency = spinEfficiency;
  id.lagS = 0.04;
  return id;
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
  // A linear plan's exact_points (a file edited by hand; the fuzzer found it) is dropped, as the
  // writer never writes one, so what is read is what is written back.
  const RunPlan edited = runPlanFromJson(
      {{"kind", "spin"}, {"f_hz", 0.5}, {"spin_deg_s", 20.0}, {"exact_points", 128}});
  EXPECT_EQ(edited.exactPoints, 256);
  EXPECT_TRUE(runPlanFromJson(toJson(edited)) == edited);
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

namespace ballcloth::device {
namespace {

const model::LinearMap kBenchMap{0.72, model::idealB()};

TEST(RunPlan, TheExcitationStaysWithinTheTravelAndTheSpeedLimitAndRestsFirst) {
  RunPlan p;
  p.kind = PlanKind::kExcite;
  const nlohmann::json j = toJson(p);
  EXPECT_EQ(j.at("kind"), "excite");
  EXPECT_EQ(runPlanFromJson(j).kind, PlanKind::kExcite);
  const ResolvedPlan r = resolvePlan(p, kBenchMap, model::Params{}, 20.0);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_TRUE(r.excitation.has_value());
  EXPECT_DOUBLE_EQ(r.periodS, 10.0);
  // Scanned independently of Excitation::peakMm(): 2 ms steps over 40 s.
  double peak = 0.0;
  double speed = 0.0;
  for (int i = 0; i <= 20000; ++i) {
    const double t = i * 0.002;
    peak = std::max(peak, r.inputAt(t).cwiseAbs().maxCoeff());
    if (i > 0) speed = std::max(speed, ((r.inputAt(t) - r.inputAt(t - 0.002)) / 0.002).cwiseAbs().maxCoeff());
    // The reference is the planner's map of the input.
    EXPECT_LT((r.referenceAt(t) - kBenchMap.forward(r.inputAt(t))).norm(), 1e-12);
  }
  EXPECT_LE(peak, 20.0);
  EXPECT_GT(peak, 15.0);  // it uses the travel
  EXPECT_LE(speed, SafetyConfig{}.maxSpeedMmPerS);
  EXPECT_EQ(r.inputAt(0.0), Eigen::Vector2d::Zero());
  EXPECT_EQ(r.inputAt(3.9), Eigen::Vector2d::Zero());  // the rest for the gyro bias
}

TEST(RunPlan, AnIdentifiedModelPlansALargerCircleWithItsMapAndLeadsTheInput) {
  IdentifiedModel id = identified(0.6, 0.8);
  const RunPlan target = spin(InverseKind::kLinear, 10.0, 1.0);
  const ResolvedPlan plain = resolvePlan(target, kBenchMap, model::Params{}, 20.0);
  const ResolvedPlan compensated = resolvePlan(target, id, model::Params{}, 20.0);
  ASSERT_TRUE(plain.ok) << plain.error;
  ASSERT_TRUE(compensated.ok) << compensated.error;
  EXPECT_EQ(compensated.plan.spinDegPerS, 10.0);  // the target is what the session records
  EXPECT_DOUBLE_EQ(compensated.plannedSpinDegPerS, 12.5);
  // The circle for 12.5 deg/s at 1 Hz (docs/model.md section 6.2): C = R sqrt(w^2 + 2w).
  const double w = 12.5 / 360.0 / 1.0;
  EXPECT_NEAR(compensated.reference.amplitudeMm, 30.0 * std::sqrt(w * w + 2.0 * w), 1e-9);
  EXPECT_EQ(compensated.input->map().k, 0.6);
  // The input leads by atan(2 pi f tau) / (2 pi f).
  const double omega = 2.0 * M_PI * 1.0;
  const double lead = std::atan(omega * 0.04) / omega;
  EXPECT_NEAR(compensated.inputAdvanceS, lead, 1e-15);
  EXPECT_LT((compensated.inputAt(0.3) - compensated.input->inputAt(0.3 + lead)).norm(), 1e-12);
  EXPECT_EQ(compensated.referenceAt(0.3), compensated.reference.at(0.3));
  EXPECT_EQ(lagAdvanceS(0.5, 0.0), 0.0);

  // An unusable model is refused, naming the field.
  id.spinEfficiency = 0.0;
  const ResolvedPlan bad = resolvePlan(target, id, model::Params{}, 20.0);
  EXPECT_FALSE(bad.ok);
  EXPECT_NE(bad.error.find("spin_efficiency"), std::string::npos) << bad.error;
}

// What a front end shows of a compensated spin (spinRequest() of compensatedPlan() on the
// identified map) is what the run resolves: it fits exactly when the run is not refused, with the
// same circle and P, over rates and frequencies on both sides of the travel.
TEST(RunPlan, TheCompensatedSpinRequestIsTheOneTheRunChecksAgainstTheTravel) {
  const IdentifiedModel id = identified(0.66, 0.6);
  const model::Params params;
  int fitting = 0;
  int refused = 0;
  for (double degPerS : {0.0, 5.0, 10.0, 20.0, 40.0}) {
    for (double fHz : {0.3, 0.5, 0.8, 1.2}) {
      const RunPlan target = spin(InverseKind::kLinear, degPerS, fHz);
      const RunPlan planned = compensatedPlan(target, id);
      EXPECT_DOUBLE_EQ(planned.spinDegPerS, degPerS / 0.6);
      EXPECT_EQ(planned.fHz, fHz);
      const model::SpinPlan shown = model::planSpin(spinRequest(planned, id.map, params, 20.0));
      ASSERT_TRUE(shown.ok) << shown.error;
      const ResolvedPlan run = resolvePlan(target, id, params, 20.0);
      EXPECT_EQ(run.ok, shown.fits) << degPerS << " deg/s at " << fHz << " Hz: " << run.error;
      if (run.ok) {
        ++fitting;
        EXPECT_DOUBLE_EQ(run.reference.amplitudeMm, shown.CMm);
        EXPECT_NEAR(run.input->peakMm().maxCoeff(), shown.PMm, 1e-9);
      } else {
        ++refused;
        ASSERT_TRUE(run.travel.has_value());
        EXPECT_DOUBLE_EQ(run.travel->PMm, shown.PMm);
      }
    }
  }
  EXPECT_GT(fitting, 0);
  EXPECT_GT(refused, 0);
  // Orbits and excitations are not compensated.
  RunPlan orbit;
  orbit.kind = PlanKind::kOrbit;
  orbit.spinDegPerS = 7.0;
  EXPECT_EQ(compensatedPlan(orbit, id).spinDegPerS, 7.0);
}

}  // namespace
}  // namespace ballcloth::device
