// The --quit-after / --screenshot driver on the real window: it saves the whole window as a PNG of
// the window's size, closes the window and reports finished; an unwritable path is reported by
// name and the program still finishes.
#include "app/gui/demo_driver.h"

#include <gtest/gtest.h>

#include <QImage>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <memory>

#include "app/gui/app_settings.h"
#include "app/gui/main_window.h"

namespace ballcloth::gui {
namespace {

struct Window {
  QTemporaryDir dir;
  std::unique_ptr<AppSettings> settings;
  std::unique_ptr<MainWindow> window;

  explicit Window(const GuiOptions& options) {
    settings = std::make_unique<AppSettings>(dir.filePath(QStringLiteral("settings.ini")));
    window = std::make_unique<MainWindow>(options, *settings);
    window->resize(900, 600);
    window->show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(window.get()));
  }
};

// Runs the driver with a 0.3 s --quit-after and the given --screenshot path on a shown window.
struct DemoRun {
  QTemporaryDir out;
  GuiOptions options;
  std::unique_ptr<Window> window;
  std::unique_ptr<DemoDriver> driver;

  explicit DemoRun(const QString& screenshotName) {
    options.simulated = true;
    options.quitAfterS = 0.3;
    options.screenshotPath = out.filePath(screenshotName).toStdString();
    options.recordDir = out.filePath(QStringLiteral("sessions")).toStdString();
    window = std::make_unique<Window>(options);
    driver = std::make_unique<DemoDriver>(options, *window->window);
  }
  QString path() const { return QString::fromStdString(options.screenshotPath); }
  // True when finished() came, and not before quitAfterS.
  bool run() {
    QSignalSpy finished(driver.get(), &DemoDriver::finished);
    driver->start();
    QCoreApplication::processEvents();
    return finished.count() == 0 && finished.wait(10000);
  }
};

TEST(DemoDriver, SavesTheWholeWindowThenClosesIt) {
  DemoRun demo(QStringLiteral("shot.png"));
  ASSERT_TRUE(demo.run());
  EXPECT_EQ(demo.driver->screenshotError(), QString());
  const QImage shot(demo.path());
  ASSERT_FALSE(shot.isNull()) << "no PNG at " << demo.path().toStdString();
  const MainWindow& w = *demo.window->window;
  EXPECT_EQ(shot.size(), w.size() * w.devicePixelRatio());
  EXPECT_FALSE(w.isVisible());
}

TEST(DemoDriver, AnUnwritableScreenshotIsReportedByNameAndTheRunStillEnds) {
  DemoRun demo(QStringLiteral("no/such/folder/shot.png"));
  ASSERT_TRUE(demo.run());
  EXPECT_TRUE(demo.driver->screenshotError().contains(demo.path()))
      << demo.driver->screenshotError().toStdString();
  EXPECT_TRUE(QImage(demo.path()).isNull());
}

}  // namespace
}  // namespace ballcloth::gui
