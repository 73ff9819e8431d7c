// The Bench set-up flow's Ports and Servos pages with real widget state against ballcloth-sim's
// bench on a pty, served in-process: a port chosen, a scan in the background that finds the
// servos (or reports two on one ID), an ID fixed and checked, an EEPROM write refused with torque
// on, and the flow opened at a page.
#include "widgets/setup/bench_setup_wizard.h"
#include "widgets/setup/fingertip_zero_page.h"
#include "widgets/setup/imu_setup_page.h"
#include "widgets/setup/save_profile_page.h"

#include <gtest/gtest.h>

#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QTest>

#include "device/dynamixel/bus_client.h"
#include "device/transport/open_transport.h"
#include "tests/support/bench_in_process.h"
#include "widgets/setup/ports_page.h"
#include "widgets/setup/servos_page.h"

namespace ballcloth::widgets {
namespace {

using testing::BenchInProcess;

constexpr int kScanBoundMs = 10000;  // a ceiling for the background scan to finish, never a wait

// With BALLCLOTH_SETUP_SCREENSHOTS set to a folder, saves what the wizard shows there, for a person
// to look at (the tests check the widgets' state, not pixels).
void saveScreenshot(QWidget& wizard, const char* name) {
  const QByteArray dir = qgetenv("BALLCLOTH_SETUP_SCREENSHOTS");
  if (dir.isEmpty()) return;
  QTest::qWait(50);  // let the layout settle before the grab
  wizard.grab().save(QString::fromUtf8(dir) + QLatin1Char('/') + QLatin1String(name));
}

class BenchSetupWizardTest : public ::testing::Test {
 protected:
  void open(BenchInProcess& bench) {
    ASSERT_TRUE(bench.ok()) << bench.error();
    wizard_ = std::make_unique<BenchSetupWizard>(context_);
    wizard_->resize(960, 680);
    wizard_->openAt(BenchSetupWizard::kPortsPage);
    ports()->servoPortBox()->setEditText(QString::fromStdString(bench.servoLink()));
    wizard_->next();
    ASSERT_EQ(wizard_->currentId(), BenchSetupWizard::kServosPage) << ports()->messageLabel()->text().toStdString();
  }
  PortsPage* ports() { return qobject_cast<PortsPage*>(wizard_->page(BenchSetupWizard::kPortsPage)); }
  ServosPage* servos() { return qobject_cast<ServosPage*>(wizard_->page(BenchSetupWizard::kServosPage)); }
  bool scan() {
    servos()->maxIdBox()->setValue(5);
    QTest::mouseClick(servos()->scanButton(), Qt::LeftButton);
    EXPECT_TRUE(servos()->busy()) << "the scan runs in the background";
    return QTest::qWaitFor([&] { return !servos()->busy(); }, kScanBoundMs);
  }
  bool waitIdle() { return QTest::qWaitFor([&] { return !servos()->busy(); }, kScanBoundMs); }

  BenchSetupContext context_;
  std::unique_ptr<BenchSetupWizard> wizard_;
};

TEST_F(BenchSetupWizardTest, PortsPageWritesTheChosenPortsAndRefusesOneForBoth) {
  BenchInProcess bench;
  ASSERT_TRUE(bench.ok()) << bench.error();
  BenchSetupWizard wizard(context_);
  wizard.openAt(BenchSetupWizard::kPortsPage);
  auto* page = qobject_cast<PortsPage*>(wizard.page(BenchSetupWizard::kPortsPage));
  EXPECT_FALSE(wizard.isModal()) << "the main window's e-stop stays in reach";
  page->servoPortBox()->setEditText(QString::fromStdString(bench.servoLink()));
  page->imuPortBox()->setEditText(QString::fromStdString(bench.servoLink()));
  wizard.next();
  EXPECT_EQ(wizard.currentId(), BenchSetupWizard::kPortsPage);
  EXPECT_FALSE(page->messageLabel()->text().isEmpty());
  page->imuPortBox()->setEditText(QStringLiteral("/dev/imu-link"));
  wizard.next();
  EXPECT_EQ(wizard.currentId(), BenchSetupWizard::kServosPage);
  EXPECT_EQ(context_.servoPort, bench.servoLink());
  EXPECT_EQ(context_.imuPort, "/dev/imu-link");
  wizard.back();
  EXPECT_EQ(wizard.currentId(), BenchSetupWizard::kPortsPage) << "every step has Back";
}

TEST_F(BenchSetupWizardTest, PortsPageShowsTheUsbSerialNumberOfAListedPort) {
  BenchSetupWizard wizard(context_);
  auto* page = qobject_cast<PortsPage*>(wizard.page(BenchSetupWizard::kPortsPage));
  wizard.resize(960, 680);
  wizard.openAt(BenchSetupWizard::kPortsPage);
  // The system's own list (read in the background) arrives first; then the test's.
  ASSERT_TRUE(QTest::qWaitFor([&] { return page->refreshButton()->isEnabled(); }, kScanBoundMs));
  device::PortInfo usb;
  usb.path = "/dev/ttyUSB0";
  usb.kind = device::PortKind::kUsb;
  usb.usbVid = 0x0403;
  usb.usbPid = 0x6014;
  usb.serialNumber = "FT6Z3ABC";
  usb.product = "U2D2";
  page->showPorts({usb});
  ASSERT_EQ(page->servoPortBox()->count(), 1);
  page->servoPortBox()->setCurrentIndex(0);
  page->imuPortBox()->setEditText(QStringLiteral("/dev/rfcomm0"));
  saveScreenshot(wizard, "bench_setup_ports.png");
  EXPECT_TRUE(page->validatePage());
  EXPECT_EQ(context_.servoPort, "/dev/ttyUSB0");
  EXPECT_EQ(context_.servoPortSerial, "FT6Z3ABC");
  EXPECT_EQ(context_.imuPort, "/dev/rfcomm0");
}

TEST_F(BenchSetupWizardTest, ServosPageScansInTheBackgroundAndListsTheServos) {
  BenchInProcess bench({1, 2}, 1000000);
  open(bench);
  EXPECT_FALSE(servos()->isComplete()) << "not before a scan";
  ASSERT_TRUE(scan());
  QTableWidget* table = servos()->servoTable();
  ASSERT_EQ(table->rowCount(), 2);
  EXPECT_EQ(table->item(0, 0)->text(), QStringLiteral("1"));
  EXPECT_EQ(table->item(1, 0)->text(), QStringLiteral("2"));
  EXPECT_TRUE(table->item(0, 1)->text().contains(QStringLiteral("XM430-W210")));
  EXPECT_EQ(table->item(0, 3)->text(), QStringLiteral("1000000"));
  EXPECT_TRUE(servos()->collisionLabel()->text().isEmpty());
  EXPECT_TRUE(servos()->isComplete());
  saveScreenshot(*wizard_, "bench_setup_servos.png");
  wizard_->next();
  EXPECT_EQ(context_.servoBaud, 1000000);
}

TEST_F(BenchSetupWizardTest, ServosPageReportsTwoServosOnOneIdAndDoesNotGoOn) {
  BenchInProcess bench({1, 1, 2});
  open(bench);
  ASSERT_TRUE(scan());
  EXPECT_TRUE(servos()->collisionLabel()->text().contains(QStringLiteral("ID 1")))
      << servos()->collisionLabel()->text().toStdString();
  EXPECT_FALSE(servos()->isComplete());
  saveScreenshot(*wizard_, "bench_setup_servos_collision.png");
}

TEST_F(BenchSetupWizardTest, ServosPageSaysWhenNothingAnswered) {
  BenchInProcess bench({1, 2}, 4500000);
  open(bench);
  ASSERT_TRUE(scan());
  EXPECT_EQ(servos()->servoTable()->rowCount(), 0);
  EXPECT_TRUE(servos()->messageLabel()->text().contains(QStringLiteral("No servo answered")));
  EXPECT_FALSE(servos()->isComplete());
}

TEST_F(BenchSetupWizardTest, ServosPageFixesAnIdAndTheFlowCanGoOn) {
  BenchInProcess bench({1, 5});
  open(bench);
  ASSERT_TRUE(scan());
  EXPECT_FALSE(servos()->isComplete()) << "ballcloth expects servos 1 and 2";
  EXPECT_TRUE(servos()->messageLabel()->text().contains(QStringLiteral("1, 2")))
      << servos()->messageLabel()->text().toStdString();
  servos()->servoTable()->selectRow(1);
  servos()->newIdBox()->setValue(2);
  QTest::mouseClick(servos()->setIdButton(), Qt::LeftButton);
  ASSERT_TRUE(waitIdle());
  EXPECT_TRUE(servos()->messageLabel()->text().contains(QStringLiteral("checked")))
      << servos()->messageLabel()->text().toStdString();
  ASSERT_EQ(servos()->servoTable()->rowCount(), 2);
  EXPECT_EQ(servos()->servoTable()->item(1, 0)->text(), QStringLiteral("2"));
  EXPECT_TRUE(servos()->isComplete());
  ASSERT_TRUE(scan());
  ASSERT_EQ(servos()->servoTable()->rowCount(), 2) << servos()->messageLabel()->text().toStdString();
  EXPECT_EQ(servos()->servoTable()->item(1, 0)->text(), QStringLiteral("2")) << "the servo kept it";
}

TEST_F(BenchSetupWizardTest, ServosPageRefusesLimitsWithTorqueOnAndSaysWhatToDo) {
  BenchInProcess bench({1, 2});
  open(bench);
  ASSERT_TRUE(scan());
  {
    // Torque on, as a servo left by a run would be.
    auto transport = device::makeTransport(bench.servoLink());
    ASSERT_TRUE(transport->open(57600).ok());
    device::dxl::BusClient bus(std::move(transport));
    ASSERT_TRUE(bus.write(1, device::dxl::reg::kTorqueEnable, 1).ok());
  }
  servos()->servoTable()->selectRow(0);
  servos()->minLimitBox()->setValue(100);
  servos()->maxLimitBox()->setValue(4000);
  QTest::mouseClick(servos()->setLimitsButton(), Qt::LeftButton);
  ASSERT_TRUE(waitIdle());
  EXPECT_TRUE(servos()->messageLabel()->text().contains(QStringLiteral("Torque off")))
      << servos()->messageLabel()->text().toStdString();
  QTest::mouseClick(servos()->torqueOffButton(), Qt::LeftButton);
  ASSERT_TRUE(waitIdle());
  QTest::mouseClick(servos()->setLimitsButton(), Qt::LeftButton);
  ASSERT_TRUE(waitIdle());
  EXPECT_TRUE(servos()->messageLabel()->text().contains(QStringLiteral("checked")))
      << servos()->messageLabel()->text().toStdString();
}

TEST_F(BenchSetupWizardTest, OpensAtAPageAndTakesMorePagesInOneCall) {
  BenchSetupWizard wizard(context_);
  wizard.openAt(BenchSetupWizard::kServosPage);
  EXPECT_EQ(wizard.currentId(), BenchSetupWizard::kServosPage);
  EXPECT_TRUE(wizard.isVisible());
  // The flow's five pages, in order, and one more after them.
  EXPECT_EQ(wizard.pageIds(), QList<int>({0, 1, 2, 3, 4}));
  EXPECT_NE(qobject_cast<FingertipZeroPage*>(wizard.page(BenchSetupWizard::kZeroPage)), nullptr);
  EXPECT_NE(qobject_cast<ImuSetupPage*>(wizard.page(BenchSetupWizard::kImuPage)), nullptr);
  EXPECT_NE(qobject_cast<SaveProfilePage*>(wizard.page(BenchSetupWizard::kSaveProfilePage)),
            nullptr);
  // Each later page opens on its own, as the Bench menu opens it.
  wizard.resize(960, 680);
  const std::pair<BenchSetupWizard::PageId, const char*> later[] = {
      {BenchSetupWizard::kZeroPage, "bench_setup_zero.png"},
      {BenchSetupWizard::kImuPage, "bench_setup_imu.png"},
      {BenchSetupWizard::kSaveProfilePage, "bench_setup_save_profile.png"}};
  for (const auto& [page, shot] : later) {
    wizard.openAt(page);
    EXPECT_EQ(wizard.currentId(), page);
    saveScreenshot(wizard, shot);
  }
  const int id = wizard.addSetupPage(new QWizardPage);
  EXPECT_EQ(id, 5);
  EXPECT_EQ(wizard.pageIds().size(), 6);
}

}  // namespace
}  // namespace ballcloth::widgets
