#include "device/hand/hand_targets.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace ballcloth::device {
namespace {

TEST(HandTargets, StartsAtTheOriginWithNoFunction) {
  const HandTargets t;
  EXPECT_FALSE(t.hasFunction());
  EXPECT_EQ(t.desiredAt(3.0), Eigen::Vector2d(0, 0));
}

TEST(HandTargets, TheLastOfFixedAndFunctionWins) {
  HandTargets t;
  t.setFixed({1.5, -2.0});
  EXPECT_EQ(t.desiredAt(10.0), Eigen::Vector2d(1.5, -2.0));
  t.setFunction([](double tS) { return Eigen::Vector2d(tS, 2.0 * tS); });
  EXPECT_TRUE(t.hasFunction());
  EXPECT_EQ(t.desiredAt(0.25), Eigen::Vector2d(0.25, 0.5)) << "evaluated at the hand's time";
  EXPECT_EQ(t.fixedMm(), Eigen::Vector2d(1.5, -2.0)) << "the fixed target is kept underneath";
  t.setFixed({4.0, 5.0});
  EXPECT_FALSE(t.hasFunction());
  EXPECT_EQ(t.desiredAt(0.25), Eigen::Vector2d(4.0, 5.0));
  t.setFunction([](double) { return Eigen::Vector2d(7.0, 7.0); });
  t.setFunction(nullptr);
  EXPECT_EQ(t.desiredAt(1.0), Eigen::Vector2d(4.0, 5.0)) << "an empty function is no function";
}

TEST(HandTargets, AThrowingFunctionGivesNoCommandAndSaysWhy) {
  HandTargets t;
  t.setFixed({1.0, 1.0});
  t.setFunction([](double tS) -> Eigen::Vector2d {
    if (tS > 1.0) throw std::runtime_error("plan ended");
    return {0.5, 0.5};
  });
  std::string error;
  EXPECT_EQ(t.desiredAt(0.5, &error), Eigen::Vector2d(0.5, 0.5));
  EXPECT_EQ(error, "");
  const Eigen::Vector2d failed = t.desiredAt(2.0, &error);
  EXPECT_TRUE(std::isnan(failed.x()) && std::isnan(failed.y())) << failed.transpose();
  EXPECT_EQ(error, "target function failed: plan ended");
  EXPECT_TRUE(t.desiredAt(2.0).array().isNaN().all()) << "no error sink needed";

  t.setFunction([](double) -> Eigen::Vector2d { throw 42; });
  EXPECT_TRUE(t.desiredAt(0.0, &error).array().isNaN().all());
  EXPECT_EQ(error, "target function failed with an unknown exception");
}

// A hand copies the targets out of its lock to evaluate them; the copy is a snapshot.
TEST(HandTargets, ACopyIsASnapshot) {
  HandTargets t;
  t.setFunction([](double tS) { return Eigen::Vector2d(tS, 0.0); });
  const HandTargets snapshot = t;
  t.setFixed({9.0, 9.0});
  EXPECT_EQ(snapshot.desiredAt(3.0), Eigen::Vector2d(3.0, 0.0));
  EXPECT_EQ(t.desiredAt(3.0), Eigen::Vector2d(9.0, 9.0));
}

}  // namespace
}  // namespace ballcloth::device
