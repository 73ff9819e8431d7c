#include "device/run/session_identification.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "device/hand/simulated_hand.h"
#include "device/run/run_controller.h"
#include "model/linear_map.h"

namespace ballcloth::device {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("ballcloth-identify-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

// Records a run of `plan` on the simulated hand (as fast as it computes) and reads it back.
RecordedSession record(const RunPlan& plan, double seconds, const SimulatedHandOptions& hand,
                       const fs::path& parent) {
  SimulatedHand h(hand);
  EXPECT_EQ(h.connect(), "");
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
  ASSERT_TRUE(id.model.gyroBiasDps.has_value());
  EXPECT_NEAR((*id.model.gyroBiasDps - Eigen::Vector3d(0.3, -0.2, 0.1)).norm(), 0.0, 0.1);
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

}  // namespace
}  // namespace ballcloth::device
