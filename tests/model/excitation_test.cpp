#include "model/excitation.h"

#include <gtest/gtest.h>

namespace ballcloth::model {
namespace {

TEST(Excitation, VelocityIsTheDerivativeOfTheInput) {
  const Excitation e = defaultExcitation(20.0, 100.0);
  const double h = 1e-6;
  for (double t : {0.5, 4.3, 5.0, 5.9, 7.0, 13.7, 31.2}) {
    const Eigen::Vector2d fd = (e.inputAt(t + h) - e.inputAt(t - h)) / (2.0 * h);
    EXPECT_LT((fd - e.velocityAt(t)).norm(), 1e-5) << t;
  }
}

TEST(Excitation, DefaultIsScaledToTheTravelAndSlowedToTheSpeedLimit) {
  const Excitation e = defaultExcitation(20.0, 100.0);
  EXPECT_NEAR(e.peakMm().maxCoeff(), 17.0, 1e-9);
  EXPECT_LE(e.peakSpeedMmPerS().maxCoeff(), 100.0);
  const Excitation slow = defaultExcitation(20.0, 30.0);
  EXPECT_NEAR(slow.peakSpeedMmPerS().maxCoeff(), 30.0, 1e-9);
  EXPECT_LT(slow.peakMm().maxCoeff(), 17.0);
  // After the rest and the fade it repeats with its period.
  const double t = e.restS + e.fadeS + 1.234;
  EXPECT_LT((e.inputAt(t) - e.inputAt(t + e.periodS())).norm(), 1e-9);
  EXPECT_FALSE(validate(e).has_value());
}

TEST(Excitation, ValidateNamesTheBadValue) {
  Excitation e = defaultExcitation(20.0, 100.0);
  e.tones[1].clear();
  EXPECT_EQ(validate(e), "excitation: finger 2 has no tone");
  e = defaultExcitation(20.0, 100.0);
  e.tones[0][1].fHz = -1.0;
  EXPECT_NE(validate(e)->find("frequency"), std::string::npos);
  e = defaultExcitation(20.0, 100.0);
  e.restS = -1.0;
  EXPECT_NE(validate(e)->find("rest"), std::string::npos);
}

}  // namespace
}  // namespace ballcloth::model
