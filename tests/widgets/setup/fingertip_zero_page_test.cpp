// The fingertip zero and direction page against ballcloth-sim's servo bus served in-process on its
// pty (tests/support/bench_thread.h): jog buttons and keys move the emulated servos by the ticks
// the distance makes, "Set zero here" records their present ticks, the direction check moves each
// fingertip and the answers set the signs, and a missing bus is said in the status line.
#include "widgets/setup/fingertip_zero_page.h"

#include <gtest/gtest.h>

#include <QDoubleSpinBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <cmath>

#include "device/dynamixel/bus_client.h"
#include "device/dynamixel/fingertip_servos.h"
#include "device/dynamixel/fingertip_zeroing.h"
#include "device/transport/open_transport.h"
#include "tests/support/bench_thread.h"

namespace ballcloth::widgets {
namespace {

// Waits (up to 10 s, a ceiling) for the page's running step to finish.
bool waitIdle(FingertipZeroPage& page) {
  return QTest::qWaitFor([&] { return !page.busy(); }, 10000);
}

// The ticks the page shows for finger (the number its label starts with).
int shownTicks(const FingertipZeroPage& page, int finger) {
  return page.fingerText(finger).section(QLatin1Char(' '), 0, 0).toInt();
}

int ticksFor(double mm) {
  return static_cast<int>(std::lround(mm / device::dxl::mmPerTickForPinionRadius(10.0)));
}

TEST(FingertipZeroPage, JogsSetsTheZeroAndConfirmsTheDirections) {
  testing::BenchThread bench("page-zero");
  ASSERT_TRUE(bench.ok()) << bench.error();
  BenchSetupContext context;
  context.servoPort = bench.servoLink();
  FingertipZeroPage page(context);
  page.resize(1280, 800);
  page.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&page));

  page.jogButton(0, 1.0)->click();
  ASSERT_TRUE(waitIdle(page));
  EXPECT_NEAR(shownTicks(page, 0), 2048 + ticksFor(1.0), 2) << page.statusText().toStdString();
  const int afterUp = shownTicks(page, 0);
  page.jogButton(0, -0.1)->click();
  ASSERT_TRUE(waitIdle(page));
  EXPECT_NEAR(shownTicks(page, 0), afterUp - ticksFor(0.1), 2);
  // Keys: Shift+PageUp is 1 mm up for finger 2.
  page.setFocus();
  QTest::keyClick(&page, Qt::Key_PageUp, Qt::ShiftModifier);
  ASSERT_TRUE(waitIdle(page));
  EXPECT_NEAR(shownTicks(page, 1), 2048 + ticksFor(1.0), 2);

  page.zeroButton()->click();
  ASSERT_TRUE(waitIdle(page));
  EXPECT_EQ(context.calibration.fingers[0].zeroTicks, shownTicks(page, 0));
  EXPECT_EQ(context.calibration.fingers[1].zeroTicks, shownTicks(page, 1));
  EXPECT_NEAR(context.calibration.fingers[1].zeroTicks, 2048 + ticksFor(1.0), 2);
  EXPECT_TRUE(page.statusText().startsWith(QStringLiteral("Zero set")))
      << page.statusText().toStdString();

  EXPECT_FALSE(page.answerButton(0, true)->isEnabled());
  page.checkButton()->click();
  ASSERT_TRUE(waitIdle(page));
  const QString moved = page.statusText()
                            .section(QStringLiteral("Finger 1 moved "), 1)
                            .section(QLatin1Char(' '), 0, 0);
  EXPECT_NEAR(moved.toInt(), ticksFor(2.0), 2) << page.statusText().toStdString();
  ASSERT_TRUE(page.answerButton(1, false)->isEnabled());
  page.answerButton(0, true)->click();
  page.answerButton(1, false)->click();
  EXPECT_EQ(context.calibration.fingers[0].sign, 1);
  EXPECT_EQ(context.calibration.fingers[1].sign, -1);

  page.pinionRadius()->setValue(12.0);
  EXPECT_DOUBLE_EQ(context.calibration.fingers[1].mmPerTick,
                   device::dxl::mmPerTickForPinionRadius(12.0));
}

// A bus that does not open is said the same way for every step, naming the port and what to do
// (not a finger: no finger was asked anything).
TEST(FingertipZeroPage, SaysWhenTheServoBusIsNotThere) {
  BenchSetupContext context;
  context.servoPort = "/nonexistent/servo";
  FingertipZeroPage page(context);
  const QString notThere = QStringLiteral(
      "The servo bus could not be opened: /nonexistent/servo does not exist: check that the "
      "device is plugged in");
  page.jogButton(1, 0.1)->click();
  ASSERT_TRUE(waitIdle(page));
  EXPECT_TRUE(page.statusText().startsWith(notThere)) << page.statusText().toStdString();
  page.zeroButton()->click();
  ASSERT_TRUE(waitIdle(page));
  EXPECT_TRUE(page.statusText().startsWith(notThere)) << page.statusText().toStdString();
  page.checkButton()->click();
  ASSERT_TRUE(waitIdle(page));
  EXPECT_TRUE(page.statusText().startsWith(notThere)) << page.statusText().toStdString();
  EXPECT_FALSE(page.statusText().contains(QStringLiteral("Finger")));
  EXPECT_EQ(context.calibration.fingers[0].zeroTicks, 2048) << "nothing changed";
  EXPECT_FALSE(page.holdsPort());
}

// The page holds the bus (torque on) from its first step until it lets it go: then the torque is
// off and another client can open the port.
TEST(FingertipZeroPage, ReleasingThePortTurnsTheTorqueOffAndFreesTheBus) {
  testing::BenchThread bench("page-zero-release");
  ASSERT_TRUE(bench.ok()) << bench.error();
  BenchSetupContext context;
  context.servoPort = bench.servoLink();
  FingertipZeroPage page(context);
  EXPECT_FALSE(page.holdsPort());
  page.jogButton(0, 1.0)->click();
  ASSERT_TRUE(waitIdle(page));
  EXPECT_TRUE(page.holdsPort());
  QSignalSpy released(&page, &FingertipZeroPage::portReleased);
  page.releasePort();
  ASSERT_TRUE(QTest::qWaitFor([&] { return released.count() == 1; }, 10000));
  EXPECT_FALSE(page.holdsPort());
  EXPECT_TRUE(page.statusText().startsWith(QStringLiteral("Torque off; ")))
      << page.statusText().toStdString();
  // The port is free: a second client opens it and finds both servos limp.
  auto transport = device::makeTransport(bench.servoLink());
  ASSERT_TRUE(transport->open(context.servoBaud).ok());
  device::dxl::BusClient bus(std::move(transport));
  device::dxl::FingertipServos servos(bus, context.calibration);
  const auto torque = servos.torqueEnabled();
  ASSERT_TRUE(torque.ok()) << torque.status.message;
  EXPECT_FALSE(torque.value);
}

}  // namespace
}  // namespace ballcloth::widgets
