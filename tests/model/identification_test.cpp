#include "model/identification.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "model/excitation.h"
#include "model/orientation.h"
#include "model/rolling.h"
#include "model/spin_plan.h"

namespace ballcloth::model {
namespace {

constexpr double kRate = 50.0;
constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// z' = (zCmd - z) / tau integrated by small Euler steps: the independent reference for the lag.
Eigen::Vector2d lagStep(const Eigen::Vector2d& z, const Eigen::Vector2d& cmd, double tau,
                        double dt) {
  return tau > 0.0 ? Eigen::Vector2d(z + dt / tau * (cmd - z)) : cmd;
}

// A ball rolled without slip along Xc = k B z(t) (model::RollingBall, docs/model.md section 5.1),
// where z follows the excitation through a first-order lag; then `eta` of the spin about the
// vertical is kept, the rest given back about e_z each step (as the simulated bench does). The
// gyro is what an ideal integrating gyro reads between samples, plus bias and noise.
IdentificationInput synthetic(const LinearMap& map, double tau, double eta,
                              const Eigen::Vector3d& biasDps, double noiseDps, double seconds,
                              const Excitation& e = defaultExcitation(20.0, 100.0)) {
  IdentificationInput in;
  const int sub = 200;  // ball and lag steps per sample
  const double dt = 1.0 / (kRate * sub);
  RollingBall model(30.0, map.forward(Eigen::Vector2d::Zero()));
  Eigen::Quaterniond Q = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond lastQ = Q;
  double modelTwist = 0.0;
  double twist = 0.0;
  Eigen::Vector2d z(0.0, 0.0);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  const int n = static_cast<int>(seconds * kRate);
  for (int i = 0; i <= n; ++i) {
    const double t = i / kRate;
    if (i > 0) {
      for (int j = 0; j < sub; ++j) {
        const double tj = t - 1.0 / kRate + (j + 1) * dt;
        z = lagStep(z, e.inputAt(tj), tau, dt);
        const Eigen::Vector3d roll = model.rollTo(map.forward(z));
        modelTwist += std::remainder(twistAboutVertical(model.orientation()) - modelTwist,
                                     2.0 * std::numbers::pi);
        const Eigen::Quaterniond rolled = (quaternionFromRotationVector(roll) * Q).normalized();
        const double rolledTwist =
            twist + std::remainder(twistAboutVertical(rolled) - twist, 2.0 * std::numbers::pi);
        const double slip = eta * modelTwist - rolledTwist;
        Q = (Eigen::Quaterniond(Eigen::AngleAxisd(slip, Eigen::Vector3d::UnitZ())) * rolled)
                .normalized();
        twist = rolledTwist + slip;
      }
    }
    Eigen::Vector3d gyro = i > 0 ? Eigen::Vector3d(rotationVectorFromQuaternion(lastQ.conjugate() * Q) *
                                                   kRate * kDegPerRad)
                                 : Eigen::Vector3d::Zero();
    lastQ = Q;
    gyro += biasDps;
    for (int a = 0; a < 3; ++a) gyro[a] += noiseDps * normal(rng);
    in.tS.push_back(t);
    in.zCmdMm.push_back(e.inputAt(t));
    in.zMm.push_back(z);
    in.gyroDps.push_back(gyro);
  }
  return in;
}

LinearMap tiltedMap() {
  LinearMap m;
  m.k = 0.65;
  const double a1 = 25.0 / kDegPerRad;
  const double a2 = 153.0 / kDegPerRad;
  m.B << std::cos(a1), std::cos(a2), std::sin(a1), std::sin(a2);
  return m;
}

TEST(IdentificationTest, RecoversTheMapTheSpinEfficiencyAndTheLagOfANoiseFreeBall) {
  const IdentificationInput in = synthetic(tiltedMap(), 0.03, 0.6, {0, 0, 0}, 0.0, 30.0);
  const Identification id = identify(in);
  ASSERT_TRUE(id.ok) << id.error;
  EXPECT_NEAR(id.k.value, 0.65, 0.65 * 0.003);
  EXPECT_NEAR(id.column1Deg.value, 25.0, 0.2);
  EXPECT_NEAR(id.column2Deg.value, 153.0, 0.2);
  EXPECT_NEAR(id.spinEfficiency.value, 0.6, 0.01);
  EXPECT_NEAR(id.lagS.value, 0.03, 0.001);
  ASSERT_TRUE(id.gyroBiasDps.has_value());  // the excitation starts with a rest
  EXPECT_LT(id.gyroBiasDps->norm(), 1e-9);
  EXPECT_LT(id.residualMm, 0.05);
  EXPECT_EQ(id.samples, 1501);
}

TEST(IdentificationTest, RemovesTheBiasFromTheRestAndItsErrorsCoverTheTruthWithNoise) {
  const Eigen::Vector3d bias(0.4, -0.3, 0.2);
  const IdentificationInput in = synthetic(tiltedMap(), 0.03, 0.8, bias, 0.5, 30.0);
  const Identification id = identify(in);
  ASSERT_TRUE(id.ok) << id.error;
  ASSERT_TRUE(id.gyroBiasDps.has_value());
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR((*id.gyroBiasDps)[a], bias[a], 4.0 * id.gyroBiasStdErrorDps[a]) << a;
    EXPECT_GT(id.gyroBiasStdErrorDps[a], 0.0);
  }
  // Within four standard errors, and the standard errors are not vacuous.
  EXPECT_NEAR(id.k.value, 0.65, 4.0 * id.k.stdError);
  EXPECT_LT(id.k.stdError, 0.02);
  EXPECT_NEAR(id.spinEfficiency.value, 0.8, std::max(4.0 * id.spinEfficiency.stdError, 0.03));
  EXPECT_LT(id.spinEfficiency.stdError, 0.1);
  EXPECT_NEAR(id.lagS.value, 0.03, 0.002);
}

TEST(IdentificationTest, LagResponseMatchesSmallStepIntegration) {
  const Excitation e = defaultExcitation(20.0, 100.0);
  std::vector<double> t;
  std::vector<Eigen::Vector2d> cmd;
  for (int i = 0; i <= 500; ++i) {
    t.push_back(i / kRate);
    cmd.push_back(e.inputAt(i / kRate));
  }
  const auto y = lagResponse(t, cmd, Eigen::Vector2d(1.0, -1.0), 0.05);
  // Reference: the command linear between samples, 2000 Euler steps per sample.
  Eigen::Vector2d z(1.0, -1.0);
  double worst = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    const int steps = 2000;
    for (int j = 1; j <= steps; ++j) {
      const double s = static_cast<double>(j) / steps;
      z = lagStep(z, (1.0 - s) * cmd[i - 1] + s * cmd[i], 0.05, 1.0 / (kRate * steps));
    }
    worst = std::max(worst, (z - y[i]).norm());
  }
  EXPECT_LT(worst, 2e-3);
}

TEST(IdentificationTest, NoLagReadsAsZero) {
  const IdentificationInput in = synthetic(tiltedMap(), 0.0, 1.0, {0, 0, 0}, 0.0, 12.0);
  const Estimate lag = fitServoLag(in.tS, in.zCmdMm, in.zMm);
  EXPECT_LT(lag.value, 1e-4);
}

TEST(IdentificationTest, TwistAboutVerticalIgnoresTheSwing) {
  const Eigen::Quaterniond twist(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  const Eigen::Quaterniond swing(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 1, 0).normalized()));
  EXPECT_NEAR(twistAboutVertical(twist * swing), 0.7, 1e-12);
  EXPECT_NEAR(twistAboutVertical(Eigen::Quaterniond(
                  Eigen::AngleAxisd(-2.5, Eigen::Vector3d::UnitZ()))),
              -2.5, 1e-12);
}

TEST(IdentificationTest, FindsTheRestAtTheStart) {
  const IdentificationInput in = synthetic(tiltedMap(), 0.03, 1.0, {0, 0, 0}, 0.0, 12.0);
  const auto rests = restSegments(in);
  ASSERT_EQ(rests.size(), 1u);
  EXPECT_EQ(rests[0].first, 0);
  // The excitation rests 4 s, then fades in slowly: the rest band ends a little after 4 s.
  EXPECT_GE(in.tS[rests[0].second], 4.0);
  EXPECT_LT(in.tS[rests[0].second], 4.6);
}

TEST(IdentificationTest, AutocorrelationInflationIsOneForWhiteNoiseAndLargeForARandomWalk) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> white(20000);
  std::vector<double> walk(20000);
  double w = 0.0;
  for (std::size_t i = 0; i < white.size(); ++i) {
    white[i] = normal(rng);
    w = 0.9 * w + normal(rng);
    walk[i] = w;
  }
  EXPECT_NEAR(autocorrelationInflation(white), 1.0, 0.03);
  // AR(1) with rho = 0.9: sqrt(1.9 / 0.1).
  EXPECT_NEAR(autocorrelationInflation(walk), std::sqrt(19.0), 0.3);
}

TEST(IdentificationTest, RefusesTooFewSamplesAndTooShortARun) {
  IdentificationInput in = synthetic(tiltedMap(), 0.03, 1.0, {0, 0, 0}, 0.0, 3.0);
  Identification id = identify(in);
  EXPECT_FALSE(id.ok);
  EXPECT_EQ(id.refusal, IdentificationRefusal::kTooFewSamples);
  EXPECT_NE(id.error.find("151 IMU samples"), std::string::npos) << id.error;

  // Enough samples, but too little time: 250 samples over 5 s.
  in = synthetic(tiltedMap(), 0.03, 1.0, {0, 0, 0}, 0.0, 5.0);
  IdentificationInput dense;
  for (int i = 0; i < 250; ++i) {
    dense.tS.push_back(i * 0.02);
    dense.zCmdMm.push_back(in.zCmdMm[i % in.zCmdMm.size()]);
    dense.zMm.push_back(in.zMm[i % in.zMm.size()]);
    dense.gyroDps.push_back(in.gyroDps[i % in.gyroDps.size()]);
  }
  id = identify(dense);
  EXPECT_EQ(id.refusal, IdentificationRefusal::kTooShort);
  EXPECT_NE(id.error.find("too short"), std::string::npos) << id.error;
}

TEST(IdentificationTest, RefusesAFingerThatBarelyMoved) {
  Excitation e = defaultExcitation(20.0, 100.0);
  for (ExcitationTone& t : e.tones[1]) t.amplitudeMm = 0.0;
  const IdentificationInput in = synthetic(tiltedMap(), 0.03, 1.0, {0, 0, 0}, 0.0, 12.0, e);
  const Identification id = identify(in);
  EXPECT_FALSE(id.ok);
  EXPECT_EQ(id.refusal, IdentificationRefusal::kZ2Still);
  EXPECT_NE(id.error.find("z2 barely moved"), std::string::npos) << id.error;
  EXPECT_NE(id.error.find("B's second column"), std::string::npos) << id.error;
}

TEST(IdentificationTest, RefusesFingersThatMovedTogether) {
  Excitation e = defaultExcitation(20.0, 100.0);
  e.tones[1] = e.tones[0];
  const IdentificationInput in = synthetic(tiltedMap(), 0.03, 1.0, {0, 0, 0}, 0.0, 12.0, e);
  const Identification id = identify(in);
  EXPECT_FALSE(id.ok);
  EXPECT_EQ(id.refusal, IdentificationRefusal::kFingersTogether);
}

TEST(IdentificationTest, RefusesNonFiniteOrOutOfOrderSamples) {
  IdentificationInput in = synthetic(tiltedMap(), 0.03, 1.0, {0, 0, 0}, 0.0, 12.0);
  in.gyroDps[17].y() = std::nan("");
  Identification id = identify(in);
  EXPECT_EQ(id.refusal, IdentificationRefusal::kBadSamples);
  EXPECT_EQ(id.refusalValue, 17.0);
  in = synthetic(tiltedMap(), 0.03, 1.0, {0, 0, 0}, 0.0, 12.0);
  in.tS[40] = in.tS[39];
  id = identify(in);
  EXPECT_EQ(id.refusal, IdentificationRefusal::kBadSamples);
  EXPECT_EQ(id.refusalValue, 40.0);
}

}  // namespace
}  // namespace ballcloth::model
