// The serial hand against ballcloth-sim over pseudo-terminals: the whole device stack (pty
// transport, Dynamixel bus client and fingertip driver, WitMotion parser, safety, recording)
// meeting the protocol-true emulation, as it would meet the bench.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "device/hand/serial_hand.h"
#include "device/hand/simulated_hand.h"
#include "device/recording/session_reader.h"
#include "device/run/run_controller.h"
#include "sim_process_support.h"
#include "tests/support/wait_for.h"

namespace ballcloth::device {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using ballcloth::testing::SimProcess;
using ballcloth::testing::waitFor;

// The asan preset (GCC's -fsanitize=address) runs the models several times slower.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

SerialHandOptions serialOptions(const SimProcess& sim, int imuBaud = 115200) {
  SerialHandOptions o;
  o.ports.servoPort = sim.servoLink();
  o.ports.imuPort = sim.imuLink();
  o.ports.imuBaud = imuBaud;
  return o;
}

RunOptions runOptions(const RunPlan& plan, double seconds, const std::filesystem::path& record) {
  RunOptions o;
  o.plan = plan;
  o.durationS = seconds;
  o.recordParent = record;
  return o;
}

RunPlan ellipseOrbit() {
  RunPlan plan;
  plan.kind = PlanKind::kOrbit;
  plan.fHz = 0.5;
  plan.orbit.type = model::OrbitType::kEllipse;
  plan.orbit.param = 1.0;
  plan.orbit.amplitudeMm = 10.0;
  return plan;
}

// The longest stretch of a recorded run over which the serial hand's command did not change. Along
// a moving orbit its servo loop moves the command every 10 ms, so a longer hold means the loop did
// not run: the machine starved it.
double longestCommandHoldS(const RecordedSession& session) {
  const auto& rows = session.samples.rows;
  double longest = 0.0;
  std::size_t from = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (rows[i].sample.zCmdMm != rows[from].sample.zCmdMm) {
      from = i;
      continue;
    }
    longest = std::max(longest, rows[i].sample.tS - rows[from].sample.tS);
  }
  return longest;
}

// The longest gap between two samples of a recorded run. The serial hand dates each sample as its
// IMU frame arrives, at ballcloth-sim's 50 Hz every 20 ms; a gap of several periods means the
// plant's frames were held (the machine starved ballcloth-sim or held its pty).
double longestSampleGapS(const RecordedSession& session) {
  const auto& rows = session.samples.rows;
  double longest = 0.0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    longest = std::max(longest, rows[i].sample.tS - rows[i - 1].sample.tS);
  }
  return longest;
}

class SerialHandSimTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(sim_.start()) << sim_.error();
    ASSERT_TRUE(probe_.ok()) << probe_.error();
  }
  SimProcess sim_;
  // Times a pty of its own beside the bench's: a link the machine took is said, not failed on.
  ballcloth::testing::PtyStallProbe probe_;
};

TEST_F(SerialHandSimTest, ConnectsWithBaudDetectionAndStreamsSamples) {
  SerialHand hand(serialOptions(sim_, 0));
  ASSERT_EQ(hand.connect().message, "");
  EXPECT_GT(hand.imuBaud(), 0);
  ASSERT_TRUE(waitFor([&] { return hand.status().imuLink == LinkState::kUp; }, 1000ms));
  std::this_thread::sleep_for(1100ms);
  const HandStatus s = hand.status();
  if (!s.torqueOn) {
    if (const auto why = probe_.explainLoss(ballcloth::testing::shortestLinkLimitS()))
      GTEST_SKIP() << *why << " (" << s.message << ")";
  }
  EXPECT_EQ(s.servoLink, LinkState::kUp);
  EXPECT_TRUE(s.torqueOn) << s.message;
  EXPECT_NEAR(s.sampleRateHz, 50.0, 3.0);  // ballcloth-sim's default rate
  EXPECT_EQ(s.droppedFrames, 0);
  std::vector<Sample> samples;
  hand.takeSamples(samples);
  ASSERT_GT(samples.size(), 40u);
  for (std::size_t i = 1; i < samples.size(); ++i) {
    EXPECT_TRUE(samples[i].hasImu);
    EXPECT_GT(samples[i].tS, samples[i - 1].tS);
  }
  // At rest on a level cloth the accelerometer reads 1 g up.
  EXPECT_NEAR(samples.back().accG.norm(), 1.0, 0.01);
  EXPECT_NEAR(samples.back().zMm.norm(), 0.0, 0.05);
}

TEST_F(SerialHandSimTest, ServosFollowTargetsWithinTravel) {
  SerialHand hand(serialOptions(sim_));
  ASSERT_EQ(hand.connect().message, "");
  hand.setTargets({5.0, -30.0});  // -30 is beyond the 20 mm travel: clamped
  const double tick = 2.0 * M_PI * 10.0 / 4096.0;
  std::vector<Sample> samples;
  ASSERT_TRUE(waitFor(
      [&] {
        hand.takeSamples(samples);
        return !samples.empty() && std::abs(samples.back().zMm.x() - 5.0) < tick &&
               std::abs(samples.back().zMm.y() + 20.0) < tick;
      },
      2000ms))
      << samples.back().zMm.transpose();
  EXPECT_NEAR(samples.back().zCmdMm.y(), -20.0, 1e-9);
}

// A spin and an orbit through the serial hand, recorded; the replayed summary is the live one.
TEST_F(SerialHandSimTest, SpinAndOrbitAreRecordedAndReplayIdentically) {
  const auto record = ballcloth::testing::makeTempDir("record");
  SerialHand hand(serialOptions(sim_));
  ASSERT_EQ(hand.connect().message, "");
  RunPlan spin;
  spin.kind = PlanKind::kSpin;
  spin.spinDegPerS = 30.0;
  spin.fHz = 1.5;  // 30 deg/s at 1 Hz needs more than the 20 mm travel
  for (const RunPlan& plan : {spin, ellipseOrbit()}) {
    RunController run(hand, runOptions(plan, 2.0, record));
    const RunSummary live = run.runFor();
    if (const auto why = ballcloth::testing::machineTookTheLink(run, probe_)) GTEST_SKIP() << *why;
    ASSERT_EQ(run.state(), RunState::kFinished) << run.error();
    EXPECT_NEAR(live.samples, 100, 6) << "2 s at 50 Hz";
    const RecordedSession session = readSession(run.sessionDir());
    ASSERT_TRUE(session.ok) << session.error;
    EXPECT_EQ(static_cast<long>(session.samples.rows.size()), live.samples);
    const RunSummary replayed = summarizeSession(session);
    EXPECT_EQ(replayed.samples, live.samples);
    EXPECT_NEAR(replayed.trackingErrorMm, live.trackingErrorMm, 1e-3);
    EXPECT_NEAR(replayed.meanSpinDegPerS, live.meanSpinDegPerS, 1e-3);
    if (plan.kind == PlanKind::kSpin) {
      EXPECT_GT(live.netRotationDeg, 0.0);
    }
  }
  std::filesystem::remove_all(record);
}

// What ballcloth-sim is for: a run through it tracks as well as the in-process simulated hand.
// The serial path adds the 100 Hz servo loop and the servos' own profile, so the tracking errors
// may differ by the lag that adds: at most 0.5 mm, or 20 % of the simulated hand's error.
//
// Only the serial run has to keep the wall clock's pace (its hand dates samples in wall time). The
// in-process hand runs as fast as it computes: its samples carry simulated time and the run
// controller works in hand time, so its result is the same at any pace. Paced to the wall clock it
// raced it: under AddressSanitizer one 1 ms step of its ball costs about 4 ms of CPU, so it fell
// behind real time and the run took as long as it lagged (past the 180 s timeout on a loaded
// machine). A sanitized build also compares over one orbit period instead of two and steps the
// in-process hand at 250 Hz, still finer than the serial hand's 100 Hz loop, for an eighth of the
// CPU.
TEST_F(SerialHandSimTest, TracksAsWellAsTheSimulatedHand) {
  const double seconds = kSanitized ? 2.0 : 4.0;  // whole periods of the 0.5 Hz orbit
  const auto record = ballcloth::testing::makeTempDir("tracks");
  SerialHand serial(serialOptions(sim_));
  ASSERT_EQ(serial.connect().message, "");
  RunController serialRun(serial, runOptions(ellipseOrbit(), seconds, record));
  const RunSummary viaSim = serialRun.runFor();
  if (const auto why = ballcloth::testing::machineTookTheLink(serialRun, probe_)) {
    GTEST_SKIP() << *why;
  }
  ASSERT_EQ(serialRun.state(), RunState::kFinished) << serialRun.error();
  const RecordedSession recorded = readSession(serialRun.sessionDir());
  std::filesystem::remove_all(record);
  ASSERT_TRUE(recorded.ok) << recorded.error;
  // A control loop that did not run for many of its periods tracks worse for a reason this test
  // does not judge (a full build beside it held it for 0.2 s and more). It says so and how long.
  const double holdS = longestCommandHoldS(recorded);
  RecordProperty("longest_command_hold_ms", std::to_string(holdS * 1000));
  const double gapS = longestSampleGapS(recorded);
  RecordProperty("longest_sample_gap_ms", std::to_string(gapS * 1000));
  std::printf("[ figure ] serial run: command held up to %.0f ms, samples %.0f ms apart at most\n",
              holdS * 1000, gapS * 1000);
  if (holdS > 0.05) {
    GTEST_SKIP() << "the serial hand's command stood still for " << holdS * 1000
                 << " ms (its loop runs every 10 ms): the machine starved the control loop, so "
                    "its tracking says nothing about the hand";
  }

  SimulatedHandOptions simOptions;
  simOptions.timeScale = 0.0;
  if (kSanitized) simOptions.controlRateHz = 250.0;
  SimulatedHand inProcess(simOptions);
  ASSERT_EQ(inProcess.connect().message, "");
  RunController simRun(inProcess, runOptions(ellipseOrbit(), seconds, {}));
  const RunSummary direct = simRun.runFor();
  ASSERT_EQ(simRun.state(), RunState::kFinished) << simRun.error();

  std::printf("[ figure ] tracking error: serial %.3f mm, simulated %.3f mm\n",
              viaSim.trackingErrorMm, direct.trackingErrorMm);
  RecordProperty("tracking_error_serial_mm", std::to_string(viaSim.trackingErrorMm));
  RecordProperty("tracking_error_simulated_mm", std::to_string(direct.trackingErrorMm));
  const double tolerance = std::max(0.5, 0.2 * direct.trackingErrorMm);
  EXPECT_NEAR(viaSim.trackingErrorMm, direct.trackingErrorMm, tolerance)
      << "serial " << viaSim.trackingErrorMm << " mm, simulated " << direct.trackingErrorMm
      << " mm";
  EXPECT_LT(viaSim.trackingErrorMm, 3.0);
}

// Pull the plug mid-run: torque off and both losses reported within 200 ms, the recording intact up
// to the loss; then plug back in: the hand reconnects and stays limp until torque is asked for.
TEST_F(SerialHandSimTest, PullingThePlugTurnsTorqueOffAndReportsTheLoss) {
  const auto record = ballcloth::testing::makeTempDir("plug");
  SerialHand hand(serialOptions(sim_));
  ASSERT_EQ(hand.connect().message, "");
  RunController run(hand, runOptions(ellipseOrbit(), 30.0, record));
  ASSERT_EQ(run.start(), "");
  std::size_t rows = 0;
  const auto runUntil = Clock::now() + 1500ms;
  while (Clock::now() < runUntil) {
    rows += run.poll().size();
    std::this_thread::sleep_for(5ms);
  }
  ASSERT_EQ(run.state(), RunState::kRunning) << run.error();
  ASSERT_TRUE(hand.status().torqueOn) << hand.status().message;

  const auto pulled = Clock::now();
  sim_.stop();
  auto lostAfterS = [&](LinkState HandStatus::*link) {
    EXPECT_TRUE(waitFor([&] { return hand.status().*link == LinkState::kLost; }, 1000ms));
    return std::chrono::duration<double>(Clock::now() - pulled).count();
  };
  const double imuLostS = lostAfterS(&HandStatus::imuLink);
  const double servoLostS = lostAfterS(&HandStatus::servoLink);
  EXPECT_FALSE(hand.status().torqueOn);
  RecordProperty("imu_loss_detected_ms", std::to_string(imuLostS * 1000));
  RecordProperty("servo_loss_detected_ms", std::to_string(servoLostS * 1000));
  EXPECT_LT(imuLostS, 0.2);
  EXPECT_LT(servoLostS, 0.2);
  const HandStatus lost = hand.status();
  EXPECT_FALSE(lost.message.empty());

  rows += run.poll().size();
  run.stop();
  const RecordedSession session = readSession(run.sessionDir());
  ASSERT_TRUE(session.ok) << session.error;
  EXPECT_EQ(session.samples.rows.size(), rows);
  EXPECT_GT(rows, 25u);  // 1.5 s at 50 Hz less the positioning
  EXPECT_FALSE(session.samples.tornLastLine);

  ASSERT_TRUE(sim_.start()) << sim_.error();
  ASSERT_TRUE(waitFor(
      [&] {
        const HandStatus s = hand.status();
        return s.imuLink == LinkState::kUp && s.servoLink == LinkState::kUp;
      },
      2000ms));
  std::this_thread::sleep_for(100ms);
  EXPECT_FALSE(hand.status().torqueOn);  // latched off by the loss
  hand.setTorque(true);
  EXPECT_TRUE(waitFor([&] { return hand.status().torqueOn; }, 500ms));
  std::filesystem::remove_all(record);
}

// A simulator that hangs (SIGSTOP) keeps its ports open: the loss shows only as silence. Within
// 200 ms both links show as in doubt, the torque still on (a busy disk delays replies that long
// and longer, and they still come); once the silence outlasts the link timeouts (the servos' own
// bus watchdog has stopped them by then) both are lost, the torque is off and the cause says how
// long the silence was. When it resumes, both links come back by themselves.
TEST_F(SerialHandSimTest, ASilentLinkIsDetectedByItsSilence) {
  const SerialHandOptions options = serialOptions(sim_);
  SerialHand hand(options);
  ASSERT_EQ(hand.connect().message, "");
  ASSERT_TRUE(waitFor([&] { return hand.status().imuLink == LinkState::kUp; }, 1000ms));
  const auto frozen = Clock::now();
  sim_.freeze();
  ASSERT_TRUE(waitFor(
      [&] {
        const HandStatus s = hand.status();
        return s.imuLink != LinkState::kUp && s.servoLink != LinkState::kUp;
      },
      1000ms))
      << "imu " << int(hand.status().imuLink) << ", servo " << int(hand.status().servoLink);
  const double doubtS = std::chrono::duration<double>(Clock::now() - frozen).count();
  RecordProperty("silence_noticed_ms", std::to_string(doubtS * 1000));
  EXPECT_LT(doubtS, 0.2);
  HandStatus s = hand.status();
  EXPECT_TRUE(s.torqueOn) << "in doubt is not lost";
  EXPECT_NE(s.message.find("replies late"), std::string::npos) << s.message;
  const double lossS = std::max(options.imuTimeoutS, options.servoTimeoutS);
  ASSERT_TRUE(waitFor(
      [&] {
        const HandStatus now = hand.status();
        return now.imuLink == LinkState::kLost && now.servoLink == LinkState::kLost;
      },
      std::chrono::milliseconds(static_cast<int>(lossS * 1000) + 1000)))
      << hand.status().message;
  const double detectedS = std::chrono::duration<double>(Clock::now() - frozen).count();
  RecordProperty("silence_detected_ms", std::to_string(detectedS * 1000));
  EXPECT_GT(detectedS, std::min(options.imuTimeoutS, options.servoTimeoutS));
  s = hand.status();
  EXPECT_FALSE(s.torqueOn);
  EXPECT_NE(s.message.find("no "), std::string::npos) << s.message;
  // Whichever link went first cut the torque, and the cause says for how long it was silent.
  EXPECT_NE(s.torqueOffCause.find(" ms (limit "), std::string::npos) << s.torqueOffCause;
  sim_.thaw();
  EXPECT_TRUE(waitFor(
      [&] {
        const HandStatus now = hand.status();
        return now.imuLink == LinkState::kUp && now.servoLink == LinkState::kUp;
      },
      2000ms))
      << hand.status().message;
}

TEST_F(SerialHandSimTest, EmergencyStopTurnsTorqueOffUntilCleared) {
  SerialHand hand(serialOptions(sim_));
  ASSERT_EQ(hand.connect().message, "");
  ASSERT_TRUE(waitFor([&] { return hand.status().torqueOn; }, 500ms));
  hand.emergencyStop();
  EXPECT_TRUE(waitFor([&] { return !hand.status().torqueOn; }, 50ms));
  EXPECT_TRUE(hand.status().emergencyStopped);
  hand.setTorque(true);
  std::this_thread::sleep_for(100ms);
  EXPECT_FALSE(hand.status().torqueOn);
  EXPECT_EQ(hand.status().message, kTorqueRefusedMessage) << "the words every hand uses";
  hand.clearEmergencyStop();
  hand.setTorque(true);
  EXPECT_TRUE(waitFor([&] { return hand.status().torqueOn; }, 500ms));
}

TEST(SerialHandConnect, SaysWhichPortIsMissing) {
  SimProcess sim;  // never started: no links
  SerialHand hand(serialOptions(sim));
  const std::string error = hand.connect().message;
  EXPECT_NE(error.find("servo bus on " + sim.servoLink()), std::string::npos) << error;
  EXPECT_EQ(hand.status().servoLink, LinkState::kDisconnected);
}

}  // namespace
}  // namespace ballcloth::device
