#include "model/number_text.h"

#include <gtest/gtest.h>

#include <limits>

namespace ballcloth::model {
namespace {

TEST(NumberText, WritesTheShortestFormWithTheMeaningfulDigits) {
  EXPECT_EQ(numberText(0.5), "0.5");
  EXPECT_EQ(numberText(0.500000001), "0.5");
  EXPECT_EQ(numberText(10.0), "10");
  EXPECT_EQ(numberText(30.0), "30");
  EXPECT_EQ(numberText(1.0234), "1.02");
  EXPECT_EQ(numberText(29.014764), "29");
  EXPECT_EQ(numberText(24.8), "24.8");
  EXPECT_EQ(numberText(100.0), "100");
  EXPECT_EQ(numberText(1234.4), "1234") << "the integer part is never rounded away";
  EXPECT_EQ(numberText(0.012345), "0.0123");
  EXPECT_EQ(numberText(-0.25), "-0.25");
  EXPECT_EQ(numberText(0.0), "0");
  EXPECT_EQ(numberText(-0.0), "0");
}

TEST(NumberText, RoundingThatCarriesDoesNotAddADigit) {
  EXPECT_EQ(numberText(9.996), "10");
  EXPECT_EQ(numberText(0.09996), "0.1");
  EXPECT_EQ(numberText(99.96), "100");
  EXPECT_EQ(numberText(-9.996), "-10");
}

TEST(NumberText, TinyHugeAndNonFiniteNumbers) {
  EXPECT_EQ(numberText(1.5e-7), "1.5e-07");
  EXPECT_EQ(numberText(2e12), "2e+12");
  EXPECT_EQ(numberText(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(numberText(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(numberText(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(NumberText, MillimetresHaveOneDecimal) {
  EXPECT_EQ(mmText(29.014764), "29.0");
  EXPECT_EQ(mmText(20.0), "20.0");
  EXPECT_EQ(mmText(11.94), "11.9");
  EXPECT_EQ(mmText(0.05), "0.1");
  EXPECT_EQ(mmText(-0.04), "0.0") << "no negative zero";
  EXPECT_EQ(mmText(-3.26), "-3.3");
}

}  // namespace
}  // namespace ballcloth::model
