#include "device/witmotion/commands.h"

#include <gtest/gtest.h>

#include "tests/support/hex_support.h"

namespace ballcloth::device::wit {
namespace {

using test::toHex;

TEST(WitCommands, VectorsOfHardwareMd) {
  EXPECT_EQ(toHex(unlockCommand()), "FF AA 69 88 B5");
  EXPECT_EQ(toHex(saveCommand()), "FF AA 00 00 00");
  EXPECT_EQ(toHex(outputRateCommand(OutputRate::k10Hz)), "FF AA 03 06 00");
  EXPECT_EQ(toHex(outputRateCommand(OutputRate::k50Hz)), "FF AA 03 08 00");
  EXPECT_EQ(toHex(outputRateCommand(OutputRate::k100Hz)), "FF AA 03 09 00");
  EXPECT_EQ(toHex(outputRateCommand(OutputRate::k200Hz)), "FF AA 03 0B 00");
  EXPECT_EQ(toHex(*baudCommand(9600)), "FF AA 04 02 00");
  EXPECT_EQ(toHex(*baudCommand(115200)), "FF AA 04 06 00");
}

TEST(WitCommands, UnsupportedRatesGiveNothing) {
  EXPECT_FALSE(baudCommand(12345));
  EXPECT_FALSE(outputRateForHz(33));
  EXPECT_EQ(outputRateForHz(200), OutputRate::k200Hz);
  EXPECT_EQ(hz(OutputRate::k50Hz), 50);
}

TEST(WitCommands, PersistentRateIsUnlockRateSave) {
  EXPECT_EQ(toHex(persistentOutputRateSequence(OutputRate::k200Hz)),
            "FF AA 69 88 B5 FF AA 03 0B 00 FF AA 00 00 00");
}

TEST(WitCommands, CommonBaudsStartWithTheTwoDefaults) {
  const auto bauds = commonBauds();
  ASSERT_GE(bauds.size(), 2u);
  EXPECT_EQ(bauds[0], 9600);
  EXPECT_EQ(bauds[1], 115200);
  for (int b : bauds) EXPECT_TRUE(baudCommand(b)) << b;
}

}  // namespace
}  // namespace ballcloth::device::wit
