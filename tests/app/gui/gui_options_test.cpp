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
  EXPECT_FALSE(r.options->spinDegPerS);
  EXPECT_FALSE(r.options->help);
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

// Each bad value is refused with exit status 2 and a message that names the option and says what
// is wrong.
TEST(GuiOptions, RefusesBadValuesNamingTheOption) {
  const auto expectRefused = [](std::vector<std::string> args, const std::string& option,
                                const std::string& what) {
    const GuiOptionsParse r = parse(args);
    EXPECT_FALSE(r.options) << args.front();
    EXPECT_EQ(r.exitStatus, 2) << r.error;
    EXPECT_NE(r.error.find(option), std::string::npos) << "want " << option << " in: " << r.error;
    EXPECT_NE(r.error.find(what), std::string::npos) << "want " << what << " in: " << r.error;
  };
  expectRefused({"--demo", "dance"}, "--demo", "dance");
  expectRefused({"--quit-after", "0"}, "--quit-after", "positive");
  expectRefused({"--quit-after", "soon"}, "--quit-after", "soon");
  expectRefused({"--spin-deg-s", "-3"}, "--spin-deg-s", "zero or more");
  expectRefused({"--spin-deg-s", "fast"}, "--spin-deg-s", "fast");
  expectRefused({"--frobnicate"}, "--frobnicate", "not expected");
  expectRefused({"--servo-port"}, "--servo-port", "");
  expectRefused({"--record-dir="}, "--record-dir", "missing");
  expectRefused({"--record-dir", ""}, "--record-dir", "needs a value");
  expectRefused({"--lang"}, "--lang", "");
  expectRefused({"--profile", "/nonexistent/bench-profile.json"}, "--profile", "does not exist");
}

TEST(GuiOptions, AProfileIsForTheBenchHand) {
  const auto r = parse({"--profile", BALLCLOTH_SOURCE_DIR "/CMakeLists.txt"});
  ASSERT_TRUE(r.options) << r.error;
  EXPECT_EQ(r.options->profileFile, BALLCLOTH_SOURCE_DIR "/CMakeLists.txt");
  const auto both = parse({"--simulated", "--profile", BALLCLOTH_SOURCE_DIR "/CMakeLists.txt"});
  EXPECT_FALSE(both.options);
  EXPECT_NE(both.error.find("--profile"), std::string::npos) << both.error;
  EXPECT_NE(both.error.find("--simulated"), std::string::npos) << both.error;
}

TEST(GuiOptions, LeavesQtsOptionsToQt) {
  const auto r = parse({"-style", "Fusion", "--simulated", "-reverse", "-widgetcount", "--bench",
                        "-platform", "offscreen"});
  ASSERT_TRUE(r.options) << r.error;
  EXPECT_TRUE(r.options->simulated) << "a Qt flag does not swallow the option after it";
  EXPECT_TRUE(r.options->bench);
}

TEST(GuiOptions, HelpAndVersionAreNotErrors) {
  const auto help = parse({"--help"});
  ASSERT_TRUE(help.options) << help.error;
  EXPECT_TRUE(help.options->help);
  EXPECT_EQ(help.exitStatus, 0);
  EXPECT_TRUE(parse({"-h"}).options->help);
  const auto version = parse({"--version"});
  ASSERT_TRUE(version.options) << version.error;
  EXPECT_TRUE(version.options->version);
}

// CLI11's help, as ballcloth-cli and ballcloth-sim print theirs, with every option and the default
// spin.
TEST(GuiOptions, TheHelpListsEveryOption) {
  const std::string usage = guiUsage();
  for (const char* option : {"--simulated", "--servo-port", "--imu-port", "--demo", "--spin-deg-s",
                             "--record-dir", "--replay", "--quit-after", "--screenshot", "--lang",
                             "--bench", "--help", "--version", "-platform"}) {
    EXPECT_NE(usage.find(option), std::string::npos) << option << " missing from:\n" << usage;
  }
  EXPECT_NE(usage.find("default 10 at 0.5 Hz"), std::string::npos) << usage;
  EXPECT_NE(usage.find("OPTIONS"), std::string::npos) << "CLI11's layout: " << usage;
}

TEST(GuiOptions, OffscreenPlatformNeedsNoDisplay) {
  EXPECT_TRUE(hasDisplay({"ballcloth", "-platform", "offscreen"}));
}

}  // namespace
}  // namespace ballcloth::gui
