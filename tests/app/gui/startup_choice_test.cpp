// The start-up choice as a table: for each command line and remembered settings, the hand the
// Connection panel shows and connects, the profile that opens first and what its ports do, and
// whether a session is replayed instead.
#include "app/gui/startup_choice.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace ballcloth::gui {
namespace {

using Start = StartupChoice::Start;
using device::HandKind;

// --profile names a file that must exist (the parser checks).
const std::string kProfile = [] {
  const std::filesystem::path p =
      std::filesystem::temp_directory_path() / "ballcloth-startup-choice-profile.json";
  std::ofstream(p) << "{}";
  return p.string();
}();

GuiOptions options(std::vector<std::string> args) {
  args.insert(args.begin(), "ballcloth");
  const GuiOptionsParse parsed = parseGuiOptions(args);
  EXPECT_TRUE(parsed.options) << parsed.error;
  return parsed.options.value_or(GuiOptions{});
}

// Remembered: a bench on ttyUSB0/rfcomm0 last connected, and a profile last used.
StartupSettings benchRemembered() {
  StartupSettings s;
  s.connection.kind = HandKind::kSerial;
  s.connection.serial.servoPort = "/dev/ttyUSB0";
  s.connection.serial.imuPort = "/dev/rfcomm0";
  s.benchProfilePath = "/home/op/.config/ballcloth/bench-profile.json";
  return s;
}

TEST(StartupChoice, AFirstStartConnectsTheSimulatedHandAndOpensNothing) {
  const StartupChoice c = chooseStartup(options({}), StartupSettings{});
  EXPECT_EQ(c.start, Start::kConnect);
  EXPECT_EQ(c.connection.kind, HandKind::kSimulated);
  EXPECT_TRUE(c.profilePath.empty());
  EXPECT_TRUE(c.replayDir.empty());
}

TEST(StartupChoice, TheTable) {
  struct Case {
    std::vector<std::string> args;
    StartupSettings settings;
    Start start;
    HandKind kind;
    std::string servoPort;  // what the Connection panel shows
    std::string profile;
    bool profileAsked;
    ProfilePorts ports;
  };
  const StartupSettings remembered = benchRemembered();
  StartupSettings simulatedLast = remembered;
  simulatedLast.connection.kind = HandKind::kSimulated;
  StartupSettings noBench;
  noBench.connection.kind = HandKind::kSerial;  // chosen once, but no port was ever set
  const std::string rememberedProfile = remembered.benchProfilePath;
  const Case cases[] = {
      // The last connection comes back, with the profile used last filling in what it lacks.
      {{},
       remembered,
       Start::kConnect,
       HandKind::kSerial,
       "/dev/ttyUSB0",
       rememberedProfile,
       false,
       ProfilePorts::kFillEmpty},
      {{},
       simulatedLast,
       Start::kConnect,
       HandKind::kSimulated,
       "/dev/ttyUSB0",
       rememberedProfile,
       false,
       ProfilePorts::kFillEmpty},
      // Nothing configured: the simulated hand, whatever kind was picked once.
      {{}, noBench, Start::kConnect, HandKind::kSimulated, "", "", false, ProfilePorts::kFillEmpty},
      // --simulated wins over a remembered bench; the profile still fills in the bench's settings.
      {{"--simulated"},
       remembered,
       Start::kConnect,
       HandKind::kSimulated,
       "/dev/ttyUSB0",
       rememberedProfile,
       false,
       ProfilePorts::kFillEmpty},
      // Ports on the command line: the bench on them; the remembered profile keeps its hands off
      // them.
      {{"--servo-port", "/tmp/sim/servo", "--imu-port", "/tmp/sim/imu"},
       remembered,
       Start::kConnect,
       HandKind::kSerial,
       "/tmp/sim/servo",
       rememberedProfile,
       false,
       ProfilePorts::kKeep},
      // --profile: the bench hand on the profile's ports, once it is open.
      {{"--profile", kProfile},
       StartupSettings{},
       Start::kConnectBench,
       HandKind::kSerial,
       "",
       kProfile,
       true,
       ProfilePorts::kReplace},
      {{"--profile", kProfile},
       remembered,
       Start::kConnectBench,
       HandKind::kSerial,
       "/dev/ttyUSB0",
       kProfile,
       true,
       ProfilePorts::kReplace},
      // --profile with ports: those ports, with the profile's calibration.
      {{"--profile", kProfile, "--servo-port", "/tmp/sim/servo", "--imu-port", "/tmp/sim/imu"},
       remembered,
       Start::kConnectBench,
       HandKind::kSerial,
       "/tmp/sim/servo",
       kProfile,
       true,
       ProfilePorts::kKeep},
      // --replay: the session instead of a hand, with the profile opened alongside.
      {{"--replay", "/tmp/session"},
       remembered,
       Start::kReplay,
       HandKind::kSerial,
       "/dev/ttyUSB0",
       rememberedProfile,
       false,
       ProfilePorts::kFillEmpty},
      {{"--replay", "/tmp/session", "--profile", kProfile},
       remembered,
       Start::kReplay,
       HandKind::kSerial,
       "/dev/ttyUSB0",
       kProfile,
       true,
       ProfilePorts::kReplace},
  };
  for (const Case& k : cases) {
    std::string line;
    for (const std::string& a : k.args) line += a + " ";
    SCOPED_TRACE("ballcloth " + line);
    const StartupChoice c = chooseStartup(options(k.args), k.settings);
    EXPECT_EQ(c.start, k.start);
    EXPECT_EQ(c.connection.kind, k.kind);
    EXPECT_EQ(c.connection.serial.servoPort, k.servoPort);
    EXPECT_EQ(c.profilePath, k.profile);
    EXPECT_EQ(c.profileAsked, k.profileAsked);
    EXPECT_EQ(c.profilePorts, k.ports);
    EXPECT_EQ(c.replayDir, k.start == Start::kReplay ? "/tmp/session" : "");
  }
}

TEST(StartupChoice, TheRememberedBenchModelAndBaudsComeBackUntouched) {
  StartupSettings s = benchRemembered();
  s.connection.serial.servoBaud = 1000000;
  s.connection.bench.spinEfficiency = 0.6;
  const StartupChoice c = chooseStartup(options({"--simulated"}), s);
  EXPECT_EQ(c.connection.serial.servoBaud, 1000000);
  EXPECT_DOUBLE_EQ(c.connection.bench.spinEfficiency, 0.6);
  EXPECT_EQ(c.connection.serial.imuPort, "/dev/rfcomm0");
}

}  // namespace
}  // namespace ballcloth::gui
