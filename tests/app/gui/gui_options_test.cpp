#include "app/gui/gui_options.h"

#include <gtest/gtest.h>

namespace ballcloth::gui {
namespace {

GuiOptionsParse parse(std::vector<std::string> args) {
  args.insert(args.begin(), "ballcloth");
  return parseGuiOptions(args);
}

TEST(GuiOptions, NothingGivenMeansTheSimulatedHandWithNoDemo) {
  const auto r = parse({});
  ASSERT_TRUE(r.options) << r.error;
  EXPECT_TRUE(r.options->servoPort.empty());
  EXPECT_EQ(r.options->demo, Demo::kNone);
  EXPECT_FALSE(r.options->quitAfterS);
}

TEST(GuiOptions, ReadsEveryOptionOfTheIssue) {
  const auto r = parse({"--servo-port", "/dev/ttyUSB0", "--imu-port=/dev/rfcomm0", "--demo", "orbit",
                        "--spin-deg-s", "45", "--record-dir", "/tmp/r", "--quit-after", "8",
                        "--screenshot", "s.png", "--lang", "ja", "-platform", "offscreen"});
  ASSERT_TRUE(r.options) << r.error;
  EXPECT_EQ(r.options->servoPort, "/dev/ttyUSB0");
  EXPECT_EQ(r.options->imuPort, "/dev/rfcomm0");
  EXPECT_EQ(r.options->demo, Demo::kOrbit);
  EXPECT_DOUBLE_EQ(*r.options->spinDegPerS, 45.0);
  EXPECT_EQ(r.options->recordDir, "/tmp/r");
  EXPECT_DOUBLE_EQ(*r.options->quitAfterS, 8.0);
  EXPECT_EQ(r.options->screenshotPath, "s.png");
  EXPECT_EQ(r.options->language, "ja");
}

TEST(GuiOptions, RefusesContradictionsWithAMessageThatNamesThem) {
  EXPECT_NE(parse({"--simulated", "--servo-port", "a", "--imu-port", "b"}).error.find("--simulated"),
            std::string::npos);
  EXPECT_NE(parse({"--servo-port", "a"}).error.find("--imu-port"), std::string::npos);
  EXPECT_NE(parse({"--replay", "d", "--demo", "spin"}).error.find("--replay"), std::string::npos);
  EXPECT_NE(parse({"--screenshot", "s.png"}).error.find("--quit-after"), std::string::npos);
}

TEST(GuiOptions, RefusesBadValues) {
  EXPECT_NE(parse({"--demo", "dance"}).error.find("spin or orbit"), std::string::npos);
  EXPECT_NE(parse({"--quit-after", "0"}).error.find("positive"), std::string::npos);
  EXPECT_NE(parse({"--quit-after", "soon"}).error.find("number"), std::string::npos);
  EXPECT_NE(parse({"--spin-deg-s", "-3"}).error.find("zero or more"), std::string::npos);
  EXPECT_NE(parse({"--frobnicate"}).error.find("--frobnicate"), std::string::npos);
  EXPECT_NE(parse({"--servo-port"}).error.find("needs a value"), std::string::npos);
}

TEST(GuiOptions, OffscreenPlatformNeedsNoDisplay) {
  EXPECT_TRUE(hasDisplay({"ballcloth", "-platform", "offscreen"}));
}

}  // namespace
}  // namespace ballcloth::gui
