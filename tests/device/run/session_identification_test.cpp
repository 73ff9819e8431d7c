#include "device/run/session_identification.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "device/hand/simulated_hand.h"
#include "device/run/run_controller.h"
#include "device/simulation/bench_model.h"
#include "model/linear_map.h"

namespace ballcloth::device {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("ballcloth-identify-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

// Records a run of `plan` on the simulated hand (as fast as it computes) and reads it back.
RecordedSession record(const RunPlan& plan, double seconds, const SimulatedHandOptions& hand,
                       const fs::path& parent) {
  SimulatedHand h(hand);
  EXPECT_EQ(h.connect().message, "");
  RunOptions r;
  r.plan = plan;
  r.durationS = seconds;
  r.recordParent = parent;
  RunController controller(h, r);
  controller.runFor();
  EXPECT_EQ(controller.state(), RunState::kFinished) << controller.error();
  return readSession(controller.sessionDir());
}

RunPlan excite() {
  RunPlan p;
  p.kind = PlanKind::kExcite;
  return p;
}

SimulatedHandOptions fastHand() {
  SimulatedHandOptions o;
  o.timeScale = 0.0;
  return o;
}

// A ball that rolls 85 % of its contact path, with a gyro bias and noise: identify's slip
// indicator (the gyro's path, less the identified bias, over the kinematic one) reads the roll
// efficiency, as the effective gain does, and the saved model keeps it.
TEST(SessionIdentification, TheSlipIndicatorReadsTheRollEfficiency) {
  SimulatedHandOptions hand = fastHand();
  hand.imu.rollEfficiency = 0.85;
  hand.imu.gyroBiasDps = {0.3, -0.2, 0.1};
  hand.imu.gyroNoiseDps = 0.3;
  const fs::path parent = scratch("slip");
  const RecordedSession session = record(excite(), 20.0, hand, parent);
  ASSERT_TRUE(session.ok) << session.error;
  const SessionIdentification id = identifySession(session);
  ASSERT_TRUE(id.ok) << id.error;
  ASSERT_TRUE(id.model.slipIndicator.has_value());
  std::printf("[figure] roll efficiency 0.85: slip indicator %.4f, gain ratio %.4f\n",
              *id.model.slipIndicator, id.model.gainRatio());
  EXPECT_NEAR(*id.model.slipIndicator, 0.85, 0.02);
  EXPECT_NEAR(id.model.gainRatio(), 0.85, 0.03);
  const IdentifiedModel back = identifiedModelFromJson(toJson(id.model));
  ASSERT_TRUE(back.slipIndicator.has_value());
  EXPECT_EQ(*back.slipIndicator, *id.model.slipIndicator);
  fs::remove_all(parent);
}

// On the planner's own model (the same geometry on both sides, no slip) the effective map is the
// fitted one, the spin efficiency 1, and the gyro bias the simulated one.
TEST(SessionIdentification, AnExcitationRunOnTheModelGivesBackItsMapAndEfficiency) {
  SimulatedHandOptions hand = fastHand();
  hand.imu.gyroBiasDps = {0.3, -0.2, 0.1};
  hand.imu.gyroNoiseDps = 0.2;
  hand.imu.rollingEfficiency = 0.7;
  const fs::path parent = scratch("model");
  const RecordedSession session = record(excite(), 20.0, hand, parent);
  ASSERT_TRUE(session.ok) << session.error;
  EXPECT_EQ(session.manifest.plan->plan.kind, PlanKind::kExcite);
  const SessionIdentification id = identifySession(session);
  ASSERT_TRUE(id.ok) << id.error;
  const model::LinearMap fitted = model::fitLinearMap(model::Params{}).map;
  EXPECT_NEAR(id.model.map.k / fitted.k, 1.0, 0.03);
  EXPECT_NEAR(id.model.kModel, fitted.k, 1e-12);
  EXPECT_NEAR(id.model.gainRatio(), 1.0, 0.03);
  for (int c = 0; c < 2; ++c) {
    const double fittedDeg = std::atan2(fitted.B(1, c), fitted.B(0, c)) * 180.0 / M_PI;
    EXPECT_NEAR(id.model.columnDeg[c], fittedDeg, 2.0) << c;
  }
  EXPECT_NEAR(id.model.spinEfficiency, 0.7, 0.05);
  // The bias axis by axis, within four of its standard errors, which must be small: 3.5 s of rest
  // at 50 Hz with 0.2 deg/s of noise give about 0.015 deg/s.
  ASSERT_TRUE(id.model.gyroBiasDps.has_value());
  const Eigen::Vector3d bias = hand.imu.gyroBiasDps;
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR((*id.model.gyroBiasDps)[a], bias[a], 4.0 * id.model.gyroBiasStdErrorDps[a]) << a;
    EXPECT_GT(id.model.gyroBiasStdErrorDps[a], 0.0) << a;
    EXPECT_LT(id.model.gyroBiasStdErrorDps[a], 0.04) << a;
  }
  // The simulated servos follow their profile closely: a lag of a few ms at most.
  EXPECT_LT(id.model.lagS, 0.01);
  EXPECT_EQ(id.model.session, session.dir.string());
  EXPECT_EQ(id.model.samples, static_cast<int>(session.samples.rows.size()));
  fs::remove_all(parent);
}

TEST(SessionIdentification, RefusesASessionWithoutIMURows) {
  RecordedSession session;
  session.ok = true;
  session.manifest.parameters = SessionParameters{};
  const SessionIdentification id = identifySession(session);
  EXPECT_FALSE(id.ok);
  EXPECT_NE(id.error.find("no IMU rows"), std::string::npos) << id.error;
}

TEST(SessionIdentification, RefusesAShortSession) {
  const fs::path parent = scratch("short");
  const RecordedSession session = record(excite(), 3.0, fastHand(), parent);
  ASSERT_TRUE(session.ok) << session.error;
  const SessionIdentification id = identifySession(session);
  EXPECT_FALSE(id.ok);
  EXPECT_NE(id.error.find("too few to identify"), std::string::npos) << id.error;
  fs::remove_all(parent);
}

// A line orbit along B's first column moves the fingers together: the columns cannot be told
// apart.
TEST(SessionIdentification, RefusesASpinWithoutIndependentFingers) {
  RunPlan line;
  line.kind = PlanKind::kOrbit;
  line.orbit.type = model::OrbitType::kLine;
  line.orbit.param = 0.0;  // along x: z1 = -z2 for the ideal B
  line.orbit.amplitudeMm = 8.0;
  line.fHz = 0.5;
  const fs::path parent = scratch("line");
  const RecordedSession session = record(line, 12.0, fastHand(), parent);
  ASSERT_TRUE(session.ok) << session.error;
  const SessionIdentification id = identifySession(session);
  EXPECT_FALSE(id.ok);
  EXPECT_NE(id.error.find("moved together"), std::string::npos) << id.error;
  fs::remove_all(parent);
}

// The acceptance bench: the planner believes a = 75, the bench has a = 78, keeps 0.6 of the spin
// and 0.9 of the rolling, lags its commands by 30 ms and has 0.5 deg/s of gyro noise (a simulated
// bench: a calibrated model, not data). Identification from a 30 s excitation run must recover
// k within 3 % of 0.9 times the bench geometry's own fitted k, B's column angles within 2 deg, the
// spin efficiency within 0.05 and the lag within 10 ms; with the identified model an open-loop
// spin must land within 15 % of its target.
BenchModel acceptanceBench() {
  BenchModel b;
  b.a = 78.0;
  b.spinEfficiency = 0.6;
  b.rollEfficiency = 0.9;
  b.servoLagS = 0.03;
  b.gyroNoiseDps = 0.5;
  return b;
}

SimulatedHandOptions benchHand(const BenchModel& bench) {
  SimulatedHandOptions o = fastHand();
  o.params = model::Params{};  // the planner's geometry; the ball uses the bench's
  applyBenchModel(bench, o);
  return o;
}

RunSummary spinOn(const SimulatedHandOptions& hand, const std::optional<IdentifiedModel>& id) {
  SimulatedHand h(hand);
  EXPECT_EQ(h.connect().message, "");
  RunOptions r;
  // The default 10 deg/s, at 0.8 Hz: planned for 10 / 0.6 deg/s, 0.5 Hz would pass the travel.
  r.plan = RunPlan{};
  r.plan.fHz = 0.8;
  r.durationS = 5.0;
  r.identified = id;
  RunController controller(h, r);
  const RunSummary s = controller.runFor();
  EXPECT_EQ(controller.state(), RunState::kFinished) << controller.error();
  return s;
}

TEST(SessionIdentification, RecoversTheAcceptanceBenchAndItsModelLandsTheOpenLoopSpin) {
  const BenchModel bench = acceptanceBench();
  const SimulatedHandOptions hand = benchHand(bench);
  const fs::path parent = scratch("acceptance");
  const RecordedSession session = record(excite(), 30.0, hand, parent);
  ASSERT_TRUE(session.ok) << session.error;
  const SessionIdentification id = identifySession(session);
  ASSERT_TRUE(id.ok) << id.error;
  const IdentifiedModel& m = id.model;

  const model::LinearMap benchMap = model::fitLinearMap(benchParams(model::Params{}, bench)).map;
  const double kExpected = bench.rollEfficiency * benchMap.k;
  EXPECT_NEAR(m.map.k / kExpected, 1.0, 0.03);
  for (int c = 0; c < 2; ++c) {
    const double benchDeg = std::atan2(benchMap.B(1, c), benchMap.B(0, c)) * 180.0 / M_PI;
    EXPECT_NEAR(m.columnDeg[c], benchDeg, 2.0) << c;
    std::printf("B column %d: %.3f deg (bench %.3f, error %.3f, SE %.3f)\n", c + 1, m.columnDeg[c],
                benchDeg, m.columnDeg[c] - benchDeg, m.columnStdErrorDeg[c]);
  }
  EXPECT_NEAR(m.spinEfficiency, bench.spinEfficiency, 0.05);
  EXPECT_NEAR(m.lagS, bench.servoLagS, 0.01);
  std::printf(
      "k: %.4f (0.9 x bench k %.4f = %.4f, error %+.2f %%, SE %.4f); k_model %.4f, "
      "gain ratio %.4f\n",
      m.map.k, benchMap.k, kExpected, 100.0 * (m.map.k / kExpected - 1.0), m.kStdError, m.kModel,
      m.gainRatio());
  std::printf("spin efficiency: %.4f (bench 0.6, error %+.4f, SE %.4f)\n", m.spinEfficiency,
              m.spinEfficiency - 0.6, m.spinEfficiencyStdError);
  std::printf("lag: %.2f ms (bench 30, error %+.2f ms, SE %.2f ms)\n", m.lagS * 1e3,
              (m.lagS - 0.03) * 1e3, m.lagStdErrorS * 1e3);
  std::printf("residual %.3f mm; identification took %.3f s for %d samples\n", m.residualMm,
              id.seconds, m.samples);

  const RunSummary plain = spinOn(hand, std::nullopt);
  const RunSummary compensated = spinOn(hand, m);
  const double target = kDefaultSpinDegPerS;
  EXPECT_NEAR(compensated.meanSpinDegPerS / target, 1.0, 0.15);
  std::printf(
      "open-loop spin, target %.1f deg/s: planner's model %.2f (%+.1f %%), identified "
      "model %.2f (%+.1f %%)\n",
      target, plain.meanSpinDegPerS, 100.0 * (plain.meanSpinDegPerS / target - 1.0),
      compensated.meanSpinDegPerS, 100.0 * (compensated.meanSpinDegPerS / target - 1.0));
  fs::remove_all(parent);
}

}  // namespace
}  // namespace ballcloth::device
