#include "device/hand/hand_factory.h"

#include <gtest/gtest.h>

namespace ballcloth::device {
namespace {

TEST(HandFactory, MakesTheSimulatedHandWithTheBenchParameters) {
  HandOptions o;
  o.params.a = 90.0;
  o.safety.travelMm = 15.0;
  HandCreation c = createHand(o);
  ASSERT_NE(c.hand, nullptr) << c.error;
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
  EXPECT_NE(c.error.find("--imu-port"), std::string::npos) << c.error;

  HandOptions replay;
  replay.kind = HandKind::kReplay;
  replay.replayDir = "/nonexistent/session";
  c = createHand(replay);
  EXPECT_EQ(c.hand, nullptr);
  EXPECT_NE(c.error.find("/nonexistent/session"), std::string::npos) << c.error;

  HandOptions bad;
  bad.params.R = -1.0;
  c = createHand(bad);
  EXPECT_EQ(c.hand, nullptr);
  EXPECT_FALSE(c.error.empty());
}

}  // namespace
}  // namespace ballcloth::device
