#include "device/dynamixel/status_error.h"

#include <gtest/gtest.h>

namespace ballcloth::device::dxl {
namespace {

TEST(StatusError, ZeroMeansNoMessage) {
  EXPECT_EQ(describeStatusError(0), "");
  EXPECT_EQ(describeHardwareError(0), "");
}

TEST(StatusError, ErrorNumbersAreDecodedFromTheLowSevenBits) {
  EXPECT_EQ(statusErrorCode(0x01), StatusErrorCode::kResultFail);
  EXPECT_EQ(statusErrorCode(0x87), StatusErrorCode::kAccess);
  EXPECT_FALSE(hasHardwareAlert(0x07));
  EXPECT_TRUE(hasHardwareAlert(0x80));
  EXPECT_NE(describeStatusError(0x03).find("CRC error"), std::string::npos);
  EXPECT_NE(describeStatusError(0x04).find("data range"), std::string::npos);
  EXPECT_NE(describeStatusError(0x05).find("data length"), std::string::npos);
  EXPECT_NE(describeStatusError(0x06).find("data limit"), std::string::npos);
  EXPECT_NE(describeStatusError(0x07).find("torque off"), std::string::npos);
  EXPECT_NE(describeStatusError(0x02).find("instruction"), std::string::npos);
  EXPECT_NE(describeStatusError(0x01).find("result fail"), std::string::npos);
  EXPECT_NE(describeStatusError(0x15).find("unknown error number 21"), std::string::npos);
}

TEST(StatusError, HardwareAlertAloneAndCombined) {
  const std::string alert = describeStatusError(0x80);
  EXPECT_NE(alert.find("Hardware Error Status"), std::string::npos);
  EXPECT_EQ(alert.find("range"), std::string::npos);
  const std::string both = describeStatusError(0x84);
  EXPECT_NE(both.find("data range"), std::string::npos);
  EXPECT_NE(both.find("hardware alert"), std::string::npos);
}

TEST(HardwareError, EachBitIsNamedAndUnknownBitsAreReported) {
  EXPECT_NE(describeHardwareError(hardware_error::kInputVoltage).find("voltage"),
            std::string::npos);
  EXPECT_NE(describeHardwareError(hardware_error::kOverheating).find("overheating"),
            std::string::npos);
  EXPECT_NE(describeHardwareError(hardware_error::kMotorEncoder).find("encoder"),
            std::string::npos);
  EXPECT_NE(describeHardwareError(hardware_error::kElectricalShock).find("shock"),
            std::string::npos);
  EXPECT_NE(describeHardwareError(hardware_error::kOverload).find("overload"), std::string::npos);
  const std::string two =
      describeHardwareError(hardware_error::kOverheating | hardware_error::kOverload);
  EXPECT_NE(two.find("overheating"), std::string::npos);
  EXPECT_NE(two.find("; overload"), std::string::npos);
  EXPECT_NE(describeHardwareError(0x42).find("unknown hardware error bits 0x42"),
            std::string::npos);
}

}  // namespace
}  // namespace ballcloth::device::dxl
