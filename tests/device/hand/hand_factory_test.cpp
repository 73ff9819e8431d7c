#include "device/hand/hand_factory.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>

#include "device/hand/simulated_hand.h"

namespace ballcloth::device {
namespace {

// The project headers a header pulls in, itself and transitively (includes are written from the
// repo root, so the path is the file).
std::set<std::string> includeClosure(const std::string& header) {
  std::set<std::string> seen;
  std::vector<std::string> todo{header};
  const std::regex include(R"re(^\s*#\s*include\s+"([^"]+)")re");
  while (!todo.empty()) {
    const std::string h = todo.back();
    todo.pop_back();
    if (!seen.insert(h).second) continue;
    std::ifstream in(std::filesystem::path(BALLCLOTH_SOURCE_DIR) / h);
    if (!in) continue;  // generated or not ours
    std::string line;
    std::smatch m;
    while (std::getline(in, line)) {
      if (std::regex_search(line, m, include)) todo.push_back(m[1]);
    }
  }
  return seen;
}

TEST(HandFactory, HeaderDoesNotPullInTheSimulator) {
  const std::set<std::string> closure = includeClosure("device/hand/hand_factory.h");
  ASSERT_TRUE(closure.count("device/hand/hand.h")) << "the scan found the includes";
  EXPECT_FALSE(closure.count("device/hand/simulated_hand.h"));
  EXPECT_FALSE(closure.count("device/simulation/ball_simulator.h"));
}

TEST(HandFactory, MakesTheSimulatedHandWithTheBenchParameters) {
  HandOptions o;
  o.params.a = 90.0;
  o.safety.travelMm = 15.0;
  HandCreation c = createHand(o);
  ASSERT_NE(c.hand, nullptr) << c.failure.message;
  EXPECT_EQ(c.hand->kind(), HandKind::kSimulated);
  const auto* sim = dynamic_cast<const SimulatedHand*>(c.hand.get());
  ASSERT_NE(sim, nullptr);
  EXPECT_EQ(sim->options().params.a, 90.0);
  EXPECT_EQ(sim->options().safety.travelMm, 15.0);
}

TEST(HandFactory, ExplainsWhatIsMissing) {
  HandOptions serial;
  serial.kind = HandKind::kSerial;
  serial.serial.servoPort = "/dev/ttyUSB0";
  HandCreation c = createHand(serial);
  EXPECT_EQ(c.hand, nullptr);
  EXPECT_EQ(c.failure.code, ConnectFailureCode::kMissingPorts);
  EXPECT_NE(c.failure.message.find("--imu-port"), std::string::npos) << c.failure.message;

  serial.serial.imuPort = "/dev/ttyUSB0";
  c = createHand(serial);
  EXPECT_EQ(c.hand, nullptr);
  EXPECT_EQ(c.failure.code, ConnectFailureCode::kSamePort);
  EXPECT_EQ(c.failure.port, "/dev/ttyUSB0");

  HandOptions replay;
  replay.kind = HandKind::kReplay;
  replay.replayDir = "/nonexistent/session";
  c = createHand(replay);
  EXPECT_EQ(c.hand, nullptr);
  EXPECT_EQ(c.failure.code, ConnectFailureCode::kSessionUnreadable);
  EXPECT_EQ(c.failure.port, "/nonexistent/session");
  EXPECT_NE(c.failure.message.find("/nonexistent/session"), std::string::npos)
      << c.failure.message;

  HandOptions bad;
  bad.params.R = -1.0;
  c = createHand(bad);
  EXPECT_EQ(c.hand, nullptr);
  EXPECT_EQ(c.failure.code, ConnectFailureCode::kInvalidOptions);
  EXPECT_FALSE(c.failure.message.empty());
}

TEST(HandFactory, AMissingPortFailsTheConnectWithItsLinkPortAndCause) {
  HandOptions serial;
  serial.kind = HandKind::kSerial;
  serial.serial.servoPort = "/nonexistent/servo-bus";
  serial.serial.imuPort = "/nonexistent/imu";
  HandCreation c = createHand(serial);
  ASSERT_NE(c.hand, nullptr) << c.failure.message;
  const ConnectFailure f = c.hand->connect();
  EXPECT_EQ(f.code, ConnectFailureCode::kPortOpen);
  EXPECT_EQ(f.link, HandLink::kServoBus);
  EXPECT_EQ(f.port, "/nonexistent/servo-bus");
  EXPECT_EQ(f.transport, TransportError::kNotFound);
  EXPECT_EQ(f.message.rfind("servo bus on /nonexistent/servo-bus: ", 0), 0u) << f.message;
}

}  // namespace
}  // namespace ballcloth::device
